// IDENT: identification of a model structure's parameters from stored
// signals (a simulation, or imported measurements simulated into a run).
//   ident ls dcmotor U -> Y [speed W] [filter BW] [hold H [H]] [fix P[: V] ...] [from RUN]
// fits thesis eq. 6-1 by least squares through state-variable filters
// (interpreter/ident), prints the estimates, simulates the fitted model open
// loop against the data (Figs. 6.4-6.9), keeps phi, phi_hat and the
// open-loop y_model as a run and the estimates in the session; `ident`
// alone shows the last ones.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "interpreter/ident/dcmotor_simulation.hpp"
#include "interpreter/ident/dcmotor_structure.hpp"
#include "interpreter/ident/fit_results.hpp"
#include "interpreter/ident/identification.hpp"
#include "interpreter/session/command_runner.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

namespace {

// Estimates to seven significant digits: more than any data here support,
// few enough to read.
constexpr int kEstimateDigits = 7;
// Standard errors, the residual and the condition number: three.
constexpr int kSpreadDigits = 3;
// C(s) = (1 + s/W)^2 with W = 20 rad/s unless `filter` says.
constexpr double kDefaultBandwidth = 20;

void print_identification(std::ostream& o, const Identification& id) {
  const LeastSquaresFit& f = id.fit;
  o << "ident " << id.method << ", " << id.structure << ": " << id.input << " -> " << id.output
    << " of run " << id.data_run << ", " << f.samples << " samples from " << format_number(id.t_first)
    << " to " << format_number(id.t_last) << "\n";
  o << "filter " << id.filter << "; friction direction from " << id.speed << "\n";
  std::vector<std::vector<std::string>> rows = {{"parameter", "estimate", "std. error"}};
  for (size_t j = 0; j < f.names.size(); ++j) {
    const Eigen::Index c = static_cast<Eigen::Index>(j);
    rows.push_back({f.names[j], format_number(f.theta(c) + 0.0, kEstimateDigits),
                    f.fixed[j] ? std::string("(fixed)") : format_number(f.standard_error(c), kSpreadDigits)});
  }
  size_t w0 = 0, w1 = 0;
  for (const auto& r : rows) {
    w0 = std::max(w0, r[0].size());
    w1 = std::max(w1, r[1].size());
  }
  for (const auto& r : rows)
    o << "  " << r[0] << std::string(w0 - r[0].size(), ' ') << "  " << std::string(w1 - r[1].size(), ' ')
      << r[1] << "  " << r[2] << "\n";
  o << "residual rms " << format_number(f.rms_residual, kSpreadDigits) << " (phi - phi_hat), condition number "
    << format_number(f.condition, kSpreadDigits) << " (" << count_text(f.free_parameters, "free parameter") << ")\n";
  if (f.correlation_samples > 0)
    o << "standard errors allow for equation errors correlated over " << f.correlation_samples
      << " samples (Newey-West)\n";
}

// One line: how far the fitted model, simulated open loop, is from the data.
void print_open_loop(std::ostream& o, const OpenLoopComparison& c, const std::string& output, const char* hold) {
  o << "open loop (u " << hold << ", from " << output << " = " << format_number(c.y0, kSpreadDigits)
    << ", speed " << format_number(c.w0 + 0.0, kSpreadDigits) << "): " << output << " - y_model rms "
    << format_number(c.rms_error, kSpreadDigits) << ", max " << format_number(c.max_error, kSpreadDigits)
    << " at t = " << format_number(c.t_max_error) << "; " << c.trajectory.switch_times.size()
    << " changes of friction mode\n";
}

Hold hold_of(const std::string& word) {
  return word == "linear" ? Hold::Linear : Hold::Zero;
}

}  // namespace

std::shared_ptr<const Results> CommandRunner::data_run(std::optional<size_t> run_arg) {
  std::shared_ptr<const Results> r;
  for (const StoredRun& run : s_.runs())
    if (run.results->analysis.empty()) r = run.results;
  if (run_arg) {
    const double n = number(*run_arg);
    r = nullptr;
    for (const StoredRun& run : s_.runs())
      if (run.number == n) r = run.results;
    if (!r)
      fail_arg(*run_arg, "no kept run numbered " + format_number(n) +
                             (s_.runs().empty() ? std::string("; no run is kept")
                                                : "; the kept runs are " + std::to_string(s_.runs().front().number) +
                                                      " to " + std::to_string(s_.runs().back().number) +
                                                      " (disp runs)"));
  }
  if (!r)
    fail(cmd_.offset,
         "no data: no simulation is kept (simu a model, or import FILE.csv and simu over its time "
         "with its sample interval)",
         cmd_.verb.length());
  return r;
}

void CommandRunner::ident() {
  if (cmd_.args.empty() ? s_.identification() && s_.identification()->method == "output error"
                        : cmd_.args[0].kind == ast::CommandArg::Kind::Word && ast::lower(word(0)) == "oe")
    return ident_oe();
  if (cmd_.args.empty()) {
    if (!s_.identification()) fail(cmd_.offset, "no identification yet (usage: ident ls dcmotor U -> Y ...)",
                                   cmd_.verb.length());
    print_identification(s_.out(), *s_.identification());
    return;
  }
  const std::string usage =
      " (usage: ident ls dcmotor U -> Y [speed W] [filter BW] [hold zoh|linear [zoh|linear]] "
      "[fix P[: V] ...] [from RUN])";
  auto keyword = [&](size_t i) {
    return cmd_.args[i].kind == ast::CommandArg::Kind::Word ? ast::lower(word(i)) : std::string();
  };
  if (keyword(0) != "ls")
    fail_arg(0, "expected the method 'ls' (least squares through state-variable filters)" + usage);
  if (cmd_.args.size() < 2) fail(cmd_.end, "expected the model structure 'dcmotor' after 'ls'" + usage);
  if (keyword(1) != "dcmotor")
    fail_arg(1, "expected the model structure 'dcmotor' (a0 y'' + a1 y' + a2 y = u - friction, "
                "thesis eq. 6-1)" + usage);
  if (cmd_.args.size() < 5) fail(cmd_.end, "expected the signals: INPUT -> OUTPUT" + usage);
  if (keyword(3) != "->") fail_arg(3, "expected '->' between the input and the output signal" + usage);

  // The options, each checked where it stands.
  const std::vector<std::string>& params = dcmotor_parameters();
  std::vector<std::optional<double>> fixed(params.size());
  std::optional<size_t> speed_arg, run_arg;
  double bandwidth = kDefaultBandwidth;
  MotorHolds holds;
  auto is_hold = [&](size_t i) { return keyword(i) == "zoh" || keyword(i) == "linear"; };
  auto need_value = [&](size_t i, const std::string& what) {
    if (i + 1 >= cmd_.args.size()) fail(cmd_.end, "expected " + what + " after '" + word(i) + "'" + usage);
  };
  for (size_t i = 5; i < cmd_.args.size(); ++i) {
    const std::string k = keyword(i);
    if (k == "speed") {
      need_value(i, "the speed signal");
      speed_arg = ++i;
    } else if (k == "filter") {
      need_value(i, "the filter's bandwidth W in rad/s (C(s) = (1 + s/W)^2)");
      bandwidth = number(++i);
      if (!(bandwidth > 0 && std::isfinite(bandwidth)))
        fail_arg(i, "the filter's bandwidth must be a positive number of rad/s, not " + format_number(bandwidth));
    } else if (k == "hold") {
      need_value(i, "'zoh' or 'linear'");
      if (!is_hold(i + 1)) fail_arg(i + 1, "expected the hold 'zoh' or 'linear', not '" + word(i + 1) + "'");
      holds.input = holds.output = hold_of(keyword(++i));
      if (i + 1 < cmd_.args.size() && is_hold(i + 1)) holds.output = hold_of(keyword(++i));
    } else if (k == "from") {
      need_value(i, "a run number (disp runs lists them)");
      run_arg = ++i;
    } else if (k == "fix") {
      need_value(i, "a parameter to fix (" + join(params, " ") + ")");
      size_t named = 0;
      while (i + 1 < cmd_.args.size()) {
        const ast::CommandArg& a = cmd_.args[i + 1];
        const bool assignment = a.kind == ast::CommandArg::Kind::Assignment;
        const std::string name = assignment ? ast::lower(a.target->name.text) : keyword(i + 1);
        const auto it = std::find(params.begin(), params.end(), name);
        if (it == params.end()) {
          if (named == 0 || assignment)
            fail_arg(i + 1, "'" + (assignment ? a.target->name.text : word(i + 1)) +
                                "' is no parameter of dcmotor" + did_you_mean(name, params) +
                                "; expected one of " + join(params, " ") + " (fix a2, or fix a2: 0.5)");
          break;  // the next option
        }
        ++i;
        const size_t j = static_cast<size_t>(it - params.begin());
        if (fixed[j]) fail_arg(i, "'" + name + "' is fixed twice");
        double v = 0;
        if (assignment) {
          if (a.target->system) fail_arg(i, "a parameter of dcmotor takes no system name");
          v = value_of(*a.value);
          if (!std::isfinite(v)) fail_arg(i, "the value of '" + name + "' must be finite, not " + format_number(v));
        }
        fixed[j] = v;
        ++named;
      }
    } else {
      fail_arg(i, "unexpected '" + word(i) + "'" +
                      did_you_mean(word(i), {"speed", "filter", "hold", "fix", "from"}) +
                      ": expected speed, filter, hold, fix or from" + usage);
    }
  }

  // The data: the latest simulation (an imported file's is one: simu over
  // its time stores its columns), or the kept run `from` names.
  const std::shared_ptr<const Results> r = data_run(run_arg);
  const size_t data_arg = run_arg.value_or(0);
  // A fit's run holds the data's u and y beside the model's, but fitting
  // them again would only repeat the fit of the run it came from.
  if (r->analysis.rfind("ident ", 0) == 0)
    fail_arg(data_arg, "run " + std::to_string(r->number) + " is a fit (" + r->analysis +
                           "), not data; identify from the run it was fitted to");
  if (r->log_x || r->points)
    fail_arg(data_arg, "run " + std::to_string(r->number) + " (" + r->analysis +
                           ") is no time series; identify from a simulation");
  auto signal = [&](size_t i) {
    const std::string name = word(i);
    int c = r->column_of(name);
    // A variable of the model under another of its names (u[c] stored as
    // u, or as u[m], the input connected to it): the column of the same
    // slot, if the run is of this model (its columns' names say so).
    if (c == -1 && s_.model()) try {
        const Model& m = *s_.model();
        const int v = variable(i);
        for (size_t k = 0; k < r->variables.size() && c == -1; ++k) {
          const int stored = r->variables[k];
          if (stored >= 0 && static_cast<size_t>(stored) < m.variables().size() &&
              m.display_name(stored) == r->names[k] &&
              m.variables()[static_cast<size_t>(stored)].slot == m.variables()[static_cast<size_t>(v)].slot)
            c = static_cast<int>(k);
        }
      } catch (const UserError&) {
        // Not a variable either: the message below names the columns.
      }
    if (c == Results::kTimeColumn) fail_arg(i, "'" + name + "' is the time, not a signal");
    if (c < 0)
      fail_arg(i, "run " + std::to_string(r->number) + " has no column '" + name + "'" +
                      did_you_mean(name, r->names) + "; its columns: " + join(r->names, " ") +
                      " (store the signal and simulate again)");
    std::vector<double> v(r->rows());
    for (size_t k = 0; k < r->rows(); ++k) v[k] = r->at(k, static_cast<size_t>(c));
    return v;
  };
  MotorData d;
  d.t = r->time;
  d.u = signal(2);
  d.y = signal(4);
  if (speed_arg) d.speed = signal(*speed_arg);

  const StateVariableFilter filter(bandwidth);
  const Regression reg = dcmotor_regression(d, filter, holds, fixed);
  std::string why;
  std::optional<LeastSquaresFit> fit = fit_least_squares(reg, why);
  if (!fit) fail(cmd_.offset, "cannot identify from run " + std::to_string(r->number) + ": " + why, cmd_.verb.length());

  auto id = std::make_shared<Identification>();
  id->structure = "dcmotor";
  id->method = "least squares";
  id->input = word(2);
  id->output = word(4);
  id->data_run = r->number;
  id->t_first = d.t.front();
  id->t_last = d.t.back();
  id->filter = filter.description() + ", " +
               (holds.input == holds.output
                    ? std::string(hold_name(holds.input))
                    : std::string(hold_name(holds.input)) + " of " + id->input + ", " +
                          hold_name(holds.output) + " of " + id->output);
  id->speed = speed_arg ? "the sign of " + word(*speed_arg) : "the slope of " + id->output + " between samples";
  id->fit = std::move(*fit);
  print_identification(s_.out(), *id);
  // The fitted model open loop, driven by the data's u as the fit held it.
  const LeastSquaresFit& f = id->fit;
  const MotorParameters estimate{f.theta(0), f.theta(1), f.theta(2), f.theta(3), f.theta(4)};
  std::optional<OpenLoopComparison> open_loop;
  if (const std::string problem = motor_parameters_problem(estimate); !problem.empty()) {
    s_.out() << "open loop: not simulated: " << problem << "\n";
  } else {
    try {
      open_loop = open_loop_comparison(d, estimate, holds.input);
      print_open_loop(s_.out(), *open_loop, id->output, hold_name(holds.input));
    } catch (const std::runtime_error& e) {
      s_.out() << "open loop: not simulated: " << e.what() << "\n";
    }
  }
  model();  // a kept run is labelled with the model (there is one whenever runs are)
  keep_response(fit_results(d.t, id->fit, reg.phi, &d, open_loop ? &*open_loop : nullptr),
                "ident ls dcmotor " + id->input + " -> " + id->output + " of run " + std::to_string(r->number));
  id->fit_run = s_.results()->number;
  s_.set_identification(std::move(id));
}

}  // namespace clyde::interp
