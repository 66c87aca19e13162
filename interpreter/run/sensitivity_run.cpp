#include "interpreter/run/sensitivity_run.hpp"

#include <algorithm>

#include "interpreter/run/sensitivity_rhs.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

OutputSensitivities output_sensitivities(const Model& m, const SolverSettings& settings,
                                         const Overrides& parameters, const Overrides& initial_values,
                                         const std::vector<int>& fitted, const std::vector<int>& variables,
                                         double t0, const std::vector<double>& times,
                                         const std::atomic<bool>* interrupt) {
  OutputSensitivities out;
  RunState st;
  if (std::string error = prepare_run(m, st, parameters, initial_values, t0); !error.empty()) {
    out.failure = error;
    return out;
  }
  ModelSensitivity problem(m, st, fitted, interrupt);
  const std::vector<uint32_t>& states = m.state_slots();
  const size_t n = states.size(), np = fitted.size(), nv = variables.size(), nt = times.size();
  std::vector<double> y0(n), pbar(np);
  for (size_t i = 0; i < n; ++i) y0[i] = st.slots[states[i]];
  for (size_t j = 0; j < np; ++j) pbar[j] = st.slots[m.variables()[static_cast<size_t>(fitted[j])].slot];
  const std::vector<double> s0 = problem.initial();
  const SensitivitySolution sol = integrate_sensitivities(settings, problem, static_cast<int>(n), static_cast<int>(np),
                                                          pbar, t0, y0.data(), s0.data(), times);
  out.steps = sol.steps;
  out.rhs_evals = sol.rhs_evals;
  out.sensitivity_rhs_evals = sol.sensitivity_rhs_evals;
  if (!sol.failure.empty()) {
    out.failure = sol.failure;
    out.differenced_blocks = problem.differenced_blocks();
    return out;
  }
  std::vector<uint32_t> slots;
  for (int v : variables) slots.push_back(m.variables()[static_cast<size_t>(v)].slot);
  out.values.resize(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(nv));
  out.d.assign(nv, Eigen::MatrixXd(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(np)));
  std::vector<const double*> s(np);
  std::vector<double> values;
  Eigen::MatrixXd d;
  for (size_t k = 0; k < nt; ++k) {
    for (size_t j = 0; j < np; ++j) s[j] = sol.s.data() + (k * np + j) * n;
    problem.outputs(times[k], sol.y.data() + k * n, s.data(), slots, values, d);
    for (size_t q = 0; q < nv; ++q) {
      out.values(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(q)) = values[q];
      out.d[q].row(static_cast<Eigen::Index>(k)) = d.row(static_cast<Eigen::Index>(q));
    }
  }
  out.differenced_blocks = problem.differenced_blocks();
  return out;
}

std::string differenced_text(const Model& m, const std::vector<int>& blocks) {
  if (blocks.empty()) return "";
  std::vector<std::string> names;
  for (int b : blocks) names.push_back(m.systems()[static_cast<size_t>(m.blocks()[static_cast<size_t>(b)].system)]->name);
  return "central differences of the units of block " + join(names, ", ");
}

}  // namespace clyde::interp
