// SIMU: a run over an interval, a repeat, or a continuation.
#include <algorithm>
#include <cmath>
#include <limits>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/progress_bar.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

namespace {

// Whether [t0, t1] is long enough for a solver to step through: more than a
// few thousand units in the last place of its end points (shorter, the
// solver's first step cannot be represented).
bool integrable(double t0, double t1) {
  const double scale = std::max({std::fabs(t0), std::fabs(t1), 1e-300 / kEpsilon});
  return t1 - t0 > 4096 * kEpsilon * scale;
}

}  // namespace

void CommandRunner::simu() {
  model();
  RunRequest req;
  // A typed store interval: positive and finite (left out, it is a
  // thousandth of the interval).
  auto store_interval = [&](size_t i) {
    const double dt = number(i);
    if (!(dt > 0) || !std::isfinite(dt))
      fail_arg(i, "the store interval must be positive (leave it out for a thousandth of the "
                  "interval), not " + format_number(dt));
    return dt;
  };
  auto finite_time = [&](size_t i) {
    const double t = number(i);
    if (!std::isfinite(t)) fail_arg(i, "times must be finite, not " + format_number(t));
    return t;
  };
  if (cmd_.args.empty()) {
    if (!s_.last_request())
      fail(cmd_.offset, "no simulation to repeat; give the interval: simu T0 T1 [DT]",
           cmd_.verb.length());
    req = *s_.last_request();
  } else if (ast::lower(word(0)) == "cont") {
    need_args(2, 3);
    if (!s_.run_state().valid)
      fail_arg(0, "nothing to continue; run 'simu T0 T1' first");
    req.resume = true;
    req.t0 = s_.run_state().t;
    req.t1 = finite_time(1);
    req.dt = cmd_.args.size() > 2 ? store_interval(2) : (s_.last_request() ? s_.last_request()->dt : 0);
    if (!(req.t1 > req.t0))
      fail_arg(1, "cont goes on to a later time than the last state's " + format_number(req.t0));
  } else {
    need_args(2, 3);
    req.t0 = finite_time(0);
    req.t1 = finite_time(1);
    if (cmd_.args.size() > 2) req.dt = store_interval(2);
    if (!(req.t1 > req.t0)) fail_arg(1, "the final time must be after the start time");
  }
  if (!cmd_.args.empty() && !integrable(req.t0, req.t1))  // T1 is argument 1 of both forms
    fail_arg(1, "the interval from " + format_number(req.t0) + " to " + format_number(req.t1) +
                    " is too short to integrate");
  // Finite ends may still be too far apart for their difference to be a
  // number (-1e308 to 1e308); the run's store points are counted from it.
  if (!cmd_.args.empty() && !std::isfinite(req.t1 - req.t0))
    fail_arg(1, "the interval from " + format_number(req.t0) + " to " + format_number(req.t1) +
                    " is too long: its length is beyond the largest number");
  if (req.dt > 0 && (req.t1 - req.t0) / req.dt > 5e7)
    fail(cmd_.offset, "more than 50 million store points; choose a larger store interval",
         cmd_.verb.length());
  const std::vector<int> store = store_list();
  std::shared_ptr<const Results> r;
  {
    ProgressBar bar(req.t0, req.t1);
    r = s_.simulate(req, store, [&](double t) { bar.update(t); });
  }
  const std::optional<Diagnostic>& failure = r->failure;
  if (r->interrupted) {
    // Not an error: the user asked for it, and nothing is lost.
    s_.out() << "simu: " << failure->message << "; the " << r->rows() << " points up to there are kept (run "
             << r->number << ")\n";
    return;
  }
  if (failure) {
    UserError e;
    Diagnostic d = *failure;
    d.source = src_;
    d.offset = cmd_.offset;
    d.length = cmd_.verb.length();
    d.message = "simulation failed: " + d.message +
                (r->number > 0 ? "; the results up to there are kept"
                               : " (no step was made; the last run stays the latest)");
    e.diagnostics.add(d);
    throw e;
  }
}

}  // namespace clyde::interp
