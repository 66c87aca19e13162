// IDENT OE: the output-error fit of any parameters of the session's model.
//   ident oe P ... -> Y [= COLUMN] ... [from RUN] [start ls] [jacobian sens|diff]
// simulates the model over the data's time, storing at the data's points,
// and adjusts P (Levenberg-Marquardt, interpreter/ident/output_error) until
// the simulated Y match the data run's COLUMNs in least squares. The
// Jacobian comes from CVODES forward sensitivities (run/sensitivity_run)
// when the model qualifies (run/sensitivity_check), else from differences
// of simulations, and the report says which and why. The trial
// simulations run on a RunState of their own and are never kept; the
// settings change, and one run is kept, only when the fit succeeds.
#include <algorithm>
#include <cmath>
#include <memory>

#include "interpreter/ident/identification.hpp"
#include "interpreter/ident/output_error.hpp"
#include "interpreter/run/sensitivity_check.hpp"
#include "interpreter/run/sensitivity_run.hpp"
#include "interpreter/run/simulator.hpp"
#include "interpreter/session/command_runner.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

namespace {

constexpr int kEstimateDigits = 7;
constexpr int kSpreadDigits = 3;
// Times of the data and of the simulation are the same point within this
// fraction of the data's sample interval.
constexpr double kSameTime = 1e-6;

// A kept column's name from a model variable's shown name: y[m] -> y_m.
std::string column_stem(std::string name) {
  std::replace(name.begin(), name.end(), '[', '_');
  name.erase(std::remove(name.begin(), name.end(), ']'), name.end());
  return name;
}

void print_output_error(std::ostream& o, const Identification& id) {
  const LeastSquaresFit& f = id.fit;
  o << "ident " << id.method << ": " << id.output << " of run " << id.data_run << ", " << f.samples
    << " residuals from " << format_number(id.t_first) << " to " << format_number(id.t_last) << "\n";
  o << id.how << "\n";
  std::vector<std::vector<std::string>> rows = {{"parameter", "estimate", "std. error", "start"}};
  for (size_t j = 0; j < f.names.size(); ++j) {
    const Eigen::Index c = static_cast<Eigen::Index>(j);
    rows.push_back({f.names[j], format_number(f.theta(c) + 0.0, kEstimateDigits),
                    format_number(f.standard_error(c), kSpreadDigits),
                    format_number(id.start(c) + 0.0, kEstimateDigits)});
  }
  std::vector<size_t> w(4, 0);
  for (const auto& r : rows)
    for (size_t k = 0; k < 4; ++k) w[k] = std::max(w[k], r[k].size());
  for (const auto& r : rows) {
    o << "  " << r[0] << std::string(w[0] - r[0].size(), ' ');
    for (size_t k = 1; k < 4; ++k) o << "  " << std::string(w[k] - r[k].size(), ' ') << r[k];
    o << "\n";
  }
  o << "rms error " << format_number(f.rms_residual, kSpreadDigits) << " (from "
    << format_number(id.start_rms_error, kSpreadDigits) << "), condition number "
    << format_number(f.condition, kSpreadDigits) << " (" << count_text(f.free_parameters, "free parameter") << ")\n";
  o << id.jacobian << "\n";
}

}  // namespace

void CommandRunner::ident_oe() {
  if (cmd_.args.empty()) {
    print_output_error(s_.out(), *s_.identification());
    return;
  }
  const std::string usage = " (usage: ident oe P ... -> Y [= COLUMN] ... [from RUN] [start ls] [jacobian sens|diff])";
  const Model& m = model();
  auto keyword = [&](size_t i) {
    return cmd_.args[i].kind == ast::CommandArg::Kind::Word ? ast::lower(word(i)) : std::string();
  };
  const size_t n_args = cmd_.args.size();

  // The parameters, up to '->'.
  std::vector<int> params;
  size_t i = 1;
  for (; i < n_args && keyword(i) != "->"; ++i) {
    if (cmd_.args[i].kind != ast::CommandArg::Kind::Word)
      fail_arg(i, "expected a parameter's name: the fit starts from the settings (set them with par first)" + usage);
    const int v = variable(i);
    const ModelVariable& mv = m.variables()[static_cast<size_t>(v)];
    if (!mv.settable_by_par())
      fail_arg(i, "'" + m.display_name(v) + "' is no parameter (par sets the parameters an output-error "
                  "fit adjusts)" + usage);
    if (std::find(params.begin(), params.end(), v) != params.end())
      fail_arg(i, "'" + m.display_name(v) + "' is named twice");
    params.push_back(v);
  }
  if (params.empty())
    fail(i < n_args ? cmd_.args[i].offset : cmd_.end, "expected the parameters to fit before '->'" + usage);
  if (i >= n_args) fail(cmd_.end, "expected '->' and the outputs to match after the parameters" + usage);
  ++i;  // '->'

  // The outputs, each with the data's column it should match.
  struct Output {
    int variable;
    size_t arg;
    std::optional<size_t> column_arg;
  };
  std::vector<Output> outputs;
  std::optional<size_t> run_arg;
  bool start_ls = false;
  size_t start_arg = 0;
  std::string jacobian_choice;  // "", "sens" or "diff"
  size_t jacobian_arg = 0;
  for (; i < n_args; ++i) {
    const std::string k = keyword(i);
    if (k == "jacobian") {
      if (i + 1 >= n_args || (keyword(i + 1) != "sens" && keyword(i + 1) != "diff"))
        fail(i + 1 < n_args ? cmd_.args[i + 1].offset : cmd_.end,
             "expected 'sens' or 'diff' after 'jacobian' (CVODES sensitivities or differences of simulations)" +
                 usage);
      jacobian_arg = i;
      jacobian_choice = keyword(++i);
    } else if (k == "from") {
      if (i + 1 >= n_args) fail(cmd_.end, "expected a run number after 'from' (disp runs lists them)" + usage);
      run_arg = ++i;
    } else if (k == "start") {
      if (i + 1 >= n_args || keyword(i + 1) != "ls")
        fail(i + 1 < n_args ? cmd_.args[i + 1].offset : cmd_.end,
             "expected 'ls' after 'start' (start from the last ident ls estimates)" + usage);
      start_arg = i;
      start_ls = true;
      ++i;
    } else if (k == "=") {
      fail_arg(i, "'=' must follow an output (Y = COLUMN)" + usage);
    } else {
      if (cmd_.args[i].kind != ast::CommandArg::Kind::Word)
        fail_arg(i, "expected an output variable, not an assignment" + usage);
      if (word(i).find('=') != std::string::npos)
        fail_arg(i, "put blanks around '=' (Y = COLUMN)" + usage);
      Output o{variable(i), i, std::nullopt};
      for (const Output& other : outputs)
        if (other.variable == o.variable) fail_arg(i, "'" + word(i) + "' is named twice");
      if (i + 1 < n_args && keyword(i + 1) == "=") {
        if (i + 2 >= n_args) fail(cmd_.end, "expected the data's column after '='" + usage);
        o.column_arg = i + 2;
        i += 2;
      }
      outputs.push_back(o);
    }
  }
  if (outputs.empty()) fail(cmd_.end, "expected the outputs to match after '->'" + usage);

  // The data: the latest simulation, or the kept run `from` names.
  // Held here: keeping the fit's run may drop the oldest.
  const std::shared_ptr<const Results> r = data_run(run_arg);
  const size_t data_arg = run_arg.value_or(0);
  if (!r->analysis.empty() || r->log_x || r->points)
    fail_arg(data_arg, "run " + std::to_string(r->number) + " (" + r->analysis +
                           ") is no time series; fit to a simulation");
  if (r->rows() < 2) fail_arg(data_arg, "run " + std::to_string(r->number) + " has fewer than 2 points");
  std::vector<int> columns;
  for (const Output& o : outputs) {
    const size_t at = o.column_arg.value_or(o.arg);
    const std::string name = o.column_arg ? word(at) : m.display_name(o.variable);
    int c = r->column_of(name);
    if (c == -1 && !o.column_arg) c = r->column_of(m.qualified_name(o.variable));
    if (c == Results::kTimeColumn) fail_arg(at, "'" + name + "' is the time, not a signal");
    if (c < 0)
      fail_arg(at, "run " + std::to_string(r->number) + " has no column '" + name + "'" +
                       did_you_mean(name, r->names) + "; its columns: " + join(r->names, " ") +
                       (o.column_arg ? std::string() : std::string(" (name the column: ") + word(o.arg) + " = COLUMN)"));
    columns.push_back(c);
  }

  // The start: the settings, the values given, or ident ls's estimates of
  // parameters of the same name.
  const size_t np = params.size();
  Eigen::VectorXd start(static_cast<Eigen::Index>(np));
  for (size_t j = 0; j < np; ++j) start(static_cast<Eigen::Index>(j)) = s_.setting(params[j]);
  std::string start_text = "the settings";
  if (start_ls) {
    const auto& id = s_.identification();
    if (!id || id->method != "least squares")
      fail_arg(start_arg, id ? "start ls needs ident ls's estimates; the last identification is " + id->method
                             : std::string("start ls needs ident ls's estimates; run ident ls first"));
    size_t matched = 0;
    for (size_t j = 0; j < np; ++j) {
      const std::string key = m.variables()[static_cast<size_t>(params[j])].key;
      for (size_t k = 0; k < id->fit.names.size(); ++k)
        if (ast::lower(id->fit.names[k]) == key) {
          start(static_cast<Eigen::Index>(j)) = id->fit.theta(static_cast<Eigen::Index>(k));
          ++matched;
        }
    }
    if (matched == 0)
      fail_arg(start_arg, "no parameter named is one ident ls estimated (" + join(id->fit.names, " ") + ")");
    start_text = "ident ls's estimates (run " + std::to_string(id->fit_run) + ")";
  }
  for (size_t j = 0; j < np; ++j)
    if (auto problem = s_.parameter_problem(params[j], start(static_cast<Eigen::Index>(j))))
      fail_arg(start_ls ? start_arg : 0, "cannot start there: " + *problem);

  // The simulation: over the data's time, storing at its sample interval,
  // each data point matched to the simulated point at its time.
  const double t0 = r->time.front(), t1 = r->time.back();
  double dt = std::numeric_limits<double>::infinity();
  for (size_t k = 1; k < r->rows(); ++k)
    if (r->time[k] > r->time[k - 1]) dt = std::min(dt, r->time[k] - r->time[k - 1]);
  if (!(t1 > t0)) fail_arg(data_arg, "run " + std::to_string(r->number) + " spans no time");
  RunRequest request;
  request.t0 = t0;
  request.t1 = t1;
  request.dt = dt;
  std::vector<int> store;
  for (const Output& o : outputs) store.push_back(o.variable);
  const size_t N = r->rows();
  Eigen::VectorXd measured(static_cast<Eigen::Index>(N * outputs.size()));
  for (size_t q = 0; q < outputs.size(); ++q)
    for (size_t k = 0; k < N; ++k)
      measured(static_cast<Eigen::Index>(q * N + k)) = r->value(k, columns[q]);
  if (!measured.allFinite()) fail_arg(data_arg, "run " + std::to_string(r->number) + "'s data are not all finite");

  const Overrides settings = s_.parameters();
  Simulator sim(m, s_.settings());
  s_.interrupt_flag() = false;
  Residuals residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& res, std::string& why) {
    Overrides pars = settings;
    for (size_t j = 0; j < np; ++j) {
      const double v = p(static_cast<Eigen::Index>(j));
      if (auto problem = s_.parameter_problem(params[j], v)) {
        why = *problem;
        return false;
      }
      pars[params[j]] = v;
    }
    RunState state;
    const Results run = sim.run(state, pars, s_.initial_values(), request, store, &s_.interrupt_flag());
    if (run.interrupted) fail(cmd_.offset, "ident oe interrupted; nothing changed", cmd_.verb.length());
    if (run.failure) {
      why = "a simulation failed: " + run.failure->message;
      return false;
    }
    // Match each data point to the simulated one at its time (a reset
    // stores two points at one time: the data's k-th there takes the k-th).
    res.resize(measured.size());
    size_t s = 0;
    for (size_t k = 0; k < N; ++k) {
      const double t = r->time[k];
      const bool repeat = k > 0 && r->time[k - 1] == t;
      if (repeat && s + 1 < run.rows() && run.time[s + 1] == run.time[s]) ++s;
      while (!repeat && s < run.rows() && run.time[s] < t - kSameTime * dt) ++s;
      if (s >= run.rows() || std::abs(run.time[s] - t) > kSameTime * dt) {
        why = "the data's point at t = " + format_number(t) + " is not on the simulation's grid " +
              format_number(t0) + " + k " + format_number(dt) + " (the data must be sampled evenly)";
        return false;
      }
      for (size_t q = 0; q < outputs.size(); ++q)
        res(static_cast<Eigen::Index>(q * N + k)) = run.at(s, q) - measured(static_cast<Eigen::Index>(q * N + k));
    }
    return true;
  };

  // The Jacobian: CVODES' sensitivities where the model qualifies (or
  // `jacobian sens` insists), else differences of simulations.
  const std::optional<std::string> obstacle = sensitivity_obstacle(m, params);
  if (jacobian_choice == "sens" && obstacle)
    fail_arg(jacobian_arg + 1, "no sensitivities for this model: " + *obstacle +
                                   "; without 'jacobian sens' ident oe differences simulations instead");
  const bool sensitivities = jacobian_choice != "diff" && !obstacle;
  const std::vector<double> times(r->time.begin(), r->time.end());
  std::string differenced;  // block units the sensitivities differenced
  ResidualJacobian sensitivity_jacobian = [&](const Eigen::VectorXd& p, Eigen::MatrixXd& J, std::string& why) {
    Overrides pars = settings;
    for (size_t j = 0; j < np; ++j) pars[params[j]] = p(static_cast<Eigen::Index>(j));
    const OutputSensitivities os = output_sensitivities(m, s_.settings(), pars, s_.initial_values(), params, store,
                                                        t0, times, &s_.interrupt_flag());
    if (s_.interrupt_flag()) fail(cmd_.offset, "ident oe interrupted; nothing changed", cmd_.verb.length());
    if (!os.failure.empty()) {
      why = "a simulation with sensitivities failed: " + os.failure +
            " (jacobian diff differences simulations instead)";
      return false;
    }
    J.resize(static_cast<Eigen::Index>(N * outputs.size()), static_cast<Eigen::Index>(np));
    for (size_t q = 0; q < outputs.size(); ++q)
      J.middleRows(static_cast<Eigen::Index>(q * N), static_cast<Eigen::Index>(N)) = os.d[q];
    differenced = differenced_text(m, os.differenced_blocks);
    return true;
  };

  OutputErrorProblem problem;
  if (sensitivities) problem.jacobian = sensitivity_jacobian;
  for (int v : params) problem.names.push_back(m.display_name(v));
  problem.start = start;
  problem.fixed.assign(np, false);
  problem.residuals = residuals;
  // The cube root of the solver's tolerance balances its noise against the
  // central difference's h^2 (1e-2 at the default 1e-6, 1e-3 at 1e-9).
  const double tol = std::max(s_.settings().rtol, 1e-15);
  problem.relative_step = std::cbrt(tol);
  problem.x_tolerance = std::max(1e-10, tol * 1e-2);
  std::string why;
  std::optional<OutputErrorFit> fit = fit_output_error(problem, why);
  if (!fit) fail(cmd_.offset, "ident oe cannot fit run " + std::to_string(r->number) + ": " + why, cmd_.verb.length());

  auto id = std::make_shared<Identification>();
  id->structure = "model";
  id->method = "output error";
  std::vector<std::string> out_names;
  for (size_t q = 0; q < outputs.size(); ++q)
    out_names.push_back(m.display_name(outputs[q].variable) + " = " + r->column_name(columns[q]));
  id->input = join(problem.names, " ");
  id->output = join(out_names, ", ");
  id->data_run = r->number;
  id->t_first = t0;
  id->t_last = t1;
  id->how = "Levenberg-Marquardt from " + start_text + ", " + count_text(fit->iterations, "iteration") + ", " +
            count_text(fit->evaluations, "simulation") +
            (sensitivities ? " and " + std::to_string(fit->jacobian_evaluations) + " with sensitivities" : "") +
            "; converged on " + fit->converged;
  const std::string se_text = "standard errors sigma^2 (J^T J)^-1";
  if (sensitivities)
    id->jacobian = "Jacobian from CVODES forward sensitivities (" + std::to_string(np) +
                   " parameters, staggered, error-controlled; their right-hand side by AD of the tapes" +
                   (differenced.empty() ? "" : ", " + differenced) + "), " + se_text;
  else
    id->jacobian = "Jacobian by central differences of whole simulations (step " +
                   format_number(problem.relative_step, 3) + " relative), not CVODES sensitivities: " +
                   (obstacle ? *obstacle : std::string("jacobian diff asked for it")) + "; " + se_text;
  id->start = start;
  id->start_rms_error = fit->start_rms_error;
  LeastSquaresFit& f = id->fit;
  f.names = problem.names;
  f.fixed = problem.fixed;
  f.theta = fit->theta;
  f.standard_error = f.white_standard_error = fit->standard_error;
  f.rms_residual = fit->rms_error;
  f.condition = fit->condition;
  f.samples = fit->samples;
  f.free_parameters = fit->free_parameters;

  // Success: the estimates become the settings, and the fit a run.
  print_output_error(s_.out(), *id);
  for (size_t j = 0; j < np; ++j) s_.set_parameter(params[j], fit->theta(static_cast<Eigen::Index>(j)));
  s_.out() << "par set to the estimates: " << [&] {
    std::string text;
    for (size_t j = 0; j < np; ++j)
      text += (j ? ", " : "") + problem.names[j] + " = " + format_number(fit->theta(static_cast<Eigen::Index>(j)), kShownDigits);
    return text;
  }() << "\n";
  Results kept;
  kept.time = r->time;
  for (size_t q = 0; q < outputs.size(); ++q) {
    const std::string stem = column_stem(m.display_name(outputs[q].variable));
    for (const char* suffix : {"_measured", "_simulated", "_error"}) kept.names.push_back(stem + suffix);
  }
  kept.data.reserve(N * kept.names.size());
  for (size_t k = 0; k < N; ++k)
    for (size_t q = 0; q < outputs.size(); ++q) {
      const double y = measured(static_cast<Eigen::Index>(q * N + k));
      const double e = fit->residual(static_cast<Eigen::Index>(q * N + k));
      kept.data.push_back(y);
      kept.data.push_back(y + e);
      kept.data.push_back(e);
    }
  kept.variables.assign(kept.names.size(), -1);
  kept.t_start = t0;
  kept.t_end = kept.t_reached = t1;
  keep_response(std::move(kept), "ident oe " + id->input + " -> " + id->output + " of run " + std::to_string(r->number));
  id->fit_run = s_.results()->number;
  s_.set_identification(std::move(id));
}

}  // namespace clyde::interp
