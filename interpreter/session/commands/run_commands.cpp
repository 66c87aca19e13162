// SIMU: a run over an interval, a repeat, or a continuation.
#include <algorithm>
#include <cmath>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/progress_bar.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

void CommandRunner::simu() {
  model();
  RunRequest req;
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
    req.t1 = number(1);
    req.dt = cmd_.args.size() > 2 ? number(2) : (s_.last_request() ? s_.last_request()->dt : 0);
    if (!(req.t1 > req.t0))
      fail_arg(1, "cont goes on to a later time than the last state's " + format_number(req.t0));
  } else {
    need_args(2, 3);
    req.t0 = number(0);
    req.t1 = number(1);
    if (cmd_.args.size() > 2) req.dt = number(2);
    if (!(req.t1 > req.t0)) fail_arg(1, "the final time must be after the start time");
  }
  if (!std::isfinite(req.t0) || !std::isfinite(req.t1)) fail(cmd_.offset, "times must be finite");
  if (req.dt < 0 || !std::isfinite(req.dt))
    fail_arg(std::min<size_t>(cmd_.args.size() - 1, req.resume ? 2 : 2), "the store interval must be positive");
  if (req.dt > 0 && (req.t1 - req.t0) / req.dt > 5e7)
    fail(cmd_.offset, "more than 50 million store points; choose a larger store interval",
         cmd_.verb.length());
  const std::vector<int> store = store_list();
  std::optional<Diagnostic> failure;
  {
    ProgressBar bar(req.t0, req.t1);
    failure = s_.simulate(req, store, [&](double t) { bar.update(t); }).results->failure;
  }
  if (failure) {
    UserError e;
    Diagnostic d = *failure;
    d.source = src_;
    d.offset = cmd_.offset;
    d.length = cmd_.verb.length();
    d.message = "simulation failed: " + d.message + "; the results up to there are kept";
    e.diagnostics.add(d);
    throw e;
  }
}

}  // namespace clyde::interp
