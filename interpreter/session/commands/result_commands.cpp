// What the runs left: DISP (values, solver statistics, events, runs),
// EXPORT (CSV or SIMNON .d) and FREQ (the dominant frequency of a signal).
#include <cmath>
#include <fstream>

#include "interpreter/session/command_runner.hpp"
#include "interpreter/analysis/frequency.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

namespace {

// "dopri45 (rel 1e-06, abs 1e-06)", "rk4 (step 0.01)".
std::string method_description(const SolverSettings& st) {
  std::string out = std::string(method_name(st.method)) + " (";
  if (is_fixed_step(st.method)) return out + "step " + format_number(st.step) + ")";
  out += "rel " + format_number(st.rtol) + ", abs " + format_number(st.atol);
  if (st.step > 0) out += ", largest step " + format_number(st.step);
  return out + ")";
}

}  // namespace

void CommandRunner::disp() {
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "solver") {
    const Results* r = s_.results();
    if (!r) fail_arg(0, "no simulation has run yet");
    if (!r->analysis.empty())
      fail_arg(0, "the last run (" + r->analysis + ") is a linear analysis, which no solver made");
    std::ostream& o = s_.out();
    const SolverSettings& st = r->settings;
    o << "method       " << method_name(st.method)
      << (is_fixed_step(st.method) ? " (fixed step " + format_number(st.step) + ")" : std::string())
      << '\n';
    if (!is_fixed_step(st.method))
      o << "tolerances   relative " << format_number(st.rtol) << ", absolute "
        << format_number(st.atol)
        << (st.step > 0 ? ", largest step " + format_number(st.step) : std::string()) << '\n';
    o << "interval     " << format_number(r->t_start) << " to " << format_number(r->t_end)
      << ", reached " << format_number(r->t_reached) << ", " << r->rows() << " points stored\n";
    o << "steps        " << r->stats.steps << '\n';
    // Every evaluation is the solver's but the one that checks the start.
    const long others = r->rhs_calls - r->stats.rhs_evals;
    o << "rhs evals    " << r->rhs_calls;
    if (others != 0)
      o << " (" << r->stats.rhs_evals << " by the solver, " << others
        << (others == 1 ? " checking the start)" : " checking the start and restarts)");
    o << '\n';
    if (!r->stats.jacobian.empty())
      o << "jacobians    " << r->stats.jacobian_evals << " (" << r->stats.jacobian << ")\n";
    o << "failures     " << r->stats.error_test_failures << " error test, "
      << r->stats.nonlinear_failures << " convergence\n";
    o << "last step    " << format_number(r->stats.last_step, 6) << '\n';
    o << "restarts     " << r->stats.restarts << " (events: " << r->events.size() << ")\n";
    o << "wall time    " << format_number(r->wall_seconds * 1e3, 4) << " ms\n";
    o << "status       " << (r->failure ? "failed: " + r->failure->message : std::string("completed"))
      << '\n';
    return;
  }
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "runs") {
    if (s_.runs().empty()) s_.out() << "no runs\n";
    for (const StoredRun& run : s_.runs()) {
      const Results& r = *run.results;
      s_.out() << "run " << run.number << ": " << join(r.systems, " ") << ", ";
      if (!r.analysis.empty())  // a linear analysis kept as a run
        s_.out() << r.analysis;
      else
        s_.out() << format_number(r.t_start, kShownDigits) << " to "
                 << format_number(r.t_reached, kShownDigits) << ", "
                 << method_description(r.settings)
                 << (r.failure ? (r.interrupted ? ", interrupted" : ", failed") : "");
      if (!r.changed.empty()) s_.out() << "; " << join(r.changed, ", ");
      s_.out() << (run.number == s_.runs().back().number ? "  (latest)" : "") << '\n';
    }
    return;
  }
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "linear") {
    disp_linear();
    return;
  }
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "events") {
    const Results* r = s_.results();
    if (!r) fail_arg(0, "no simulation has run yet");
    if (r->events.empty()) s_.out() << "no events\n";
    for (const EventRecord& e : r->events)
      s_.out() << "t = " << format_number(e.time, 15) << "  " << e.what << '\n';
    return;
  }
  const Model& m = model();
  std::vector<int> vars;
  if (cmd_.args.empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v)
      if (m.variables()[v].kind != VarKind::Time) vars.push_back(static_cast<int>(v));
  } else {
    for (size_t i = 0; i < cmd_.args.size(); ++i) vars.push_back(variable_or_time(i));
  }
  bool non_finite = false;
  for (int v : vars) {
    const std::optional<double> value = v == kTime ? s_.current_time() : s_.current_value(v);
    s_.out() << (v == kTime ? std::string("t") : m.display_name(v)) << " = "
             << (value ? format_number(*value, kShownDigits) : std::string("(not computed yet; run simu)")) << '\n';
    non_finite = non_finite || (value && !std::isfinite(*value));
  }
  // Say where a non-finite value came from, as a failed run does.
  if (non_finite)
    for (const Diagnostic& note : s_.why_not_finite()) print(s_.out(), note);
}

void CommandRunner::export_results() {
  need_args(1, 100000);
  const Results* r = s_.results();
  if (!r) fail(cmd_.offset, "nothing to export: no simulation has run yet", cmd_.verb.length());
  const std::string file = word(0);
  std::vector<int> columns;
  for (size_t i = 1; i < cmd_.args.size(); ++i) {
    if (!r->analysis.empty()) {  // a linear analysis: its columns are no model variables
      const int c = r->column_of(word(i));
      if (c == -1)
        fail_arg(i, "the last run (" + r->analysis + ") has no column '" + word(i) + "'" +
                        did_you_mean(word(i), r->names) + "; its columns: " + r->time_name + " " +
                        join(r->names, " "));
      if (c != Results::kTimeColumn) columns.push_back(c);
      continue;
    }
    const int v = variable_or_time(i);
    if (v == kTime) continue;  // always the first column
    int column = -1;
    for (size_t c = 0; c < r->variables.size(); ++c)
      if (r->variables[c] == v) column = static_cast<int>(c);
    if (column < 0) {
      if (model().variables()[v].kind == VarKind::Time) continue;  // always the first column
      fail_arg(i, "'" + model().display_name(v) +
                      "' was not stored in the last run; add it to the store list and simulate again");
    }
    columns.push_back(column);
  }
  const fs::path path(file);
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  if (!out) fail_arg(0, "cannot write '" + file + "'" + (ec ? ": " + ec.message() : std::string()));
  if (ast::lower(path.extension().string()) == ".d")
    write_simnon(out, *r, columns);
  else
    write_csv(out, *r, columns);
  out.close();
  if (!out) fail_arg(0, "cannot write '" + file + "'");
}

void CommandRunner::freq() {
  need_args(1, 3);
  const Results* r = s_.results();
  if (!r) fail(cmd_.offset, "no simulation has run yet", cmd_.verb.length());
  const int v = variable(0);
  if (model().variables()[v].kind == VarKind::Time) fail_arg(0, "'" + word(0) + "' is the time itself");
  int column = -1;
  for (size_t c = 0; c < r->variables.size(); ++c)
    if (r->variables[c] == v) column = static_cast<int>(c);
  if (column < 0)
    fail_arg(0, "'" + model().display_name(v) + "' was not stored in the last run");
  const double from = cmd_.args.size() > 1 ? number(1) : r->t_start;
  const double to = cmd_.args.size() > 2 ? number(2) : r->t_reached;
  if (cmd_.args.size() > 2 && !(to > from))
    fail_arg(2, "T1 must be after T0 (" + format_number(from) + ")");
  std::vector<double> t, y;
  for (size_t i = 0; i < r->rows(); ++i)
    if (r->time[i] >= from && r->time[i] <= to) {
      t.push_back(r->time[i]);
      y.push_back(r->at(i, static_cast<size_t>(column)));
    }
  std::string why;
  auto f = dominant_frequency(t, y, why);
  if (!f) fail_arg(0, why);
  const double two_pi = 2 * 3.14159265358979323846;
  s_.out() << "freq " << r->names[static_cast<size_t>(column)] << ": "
           << format_number(f->crossings_omega, 6) << " rad/s (" << format_number(f->crossings_omega / two_pi, 6)
           << " Hz) from " << f->crossings << " mean crossings; spectral peak "
           << format_number(f->spectrum_omega, 6) << " rad/s (" << format_number(f->spectrum_omega / two_pi, 6)
           << " Hz)\n";
}

}  // namespace clyde::interp
