#include "interpreter/analysis/linearise.hpp"

#include "interpreter/run/jacobian.hpp"
#include "interpreter/run/model_ode.hpp"

namespace clyde::interp {

namespace {

// As the simulator decides modes at the start: a mode's change may change
// another, so until none moves (bounded, as there).
constexpr int kModeIterations = 32;

}  // namespace

RunState operating_point(const Model& m, const Overrides& parameters,
                         const Overrides& initial_values, std::string& why) {
  RunState st;
  why = prepare_run(m, st, parameters, initial_values, 0.0);
  if (!why.empty()) return st;
  for (int i = 0; i < kModeIterations && !m.modes().empty(); ++i) {
    const std::vector<double> before = st.modes;
    run_updating(m.rhs(), st.slots.data(), st.modes.data(), nullptr);
    if (before == st.modes) break;
  }
  run(m.rhs(), st.slots.data(), st.modes.data());
  run(m.rest(), st.slots.data(), st.modes.data());
  st.valid = true;
  return st;
}

std::optional<LinearModel> linearise(const Model& m, const Overrides& parameters,
                                     const Overrides& initial_values,
                                     const std::vector<int>& inputs,
                                     const std::vector<int>& outputs, std::string& why) {
  RunState st = operating_point(m, parameters, initial_values, why);
  if (!why.empty()) return std::nullopt;
  const size_t n = m.state_slots().size();
  std::vector<uint32_t> columns(m.state_slots()), rows(m.derivative_slots());
  for (int v : inputs) columns.push_back(m.variables()[v].slot);
  for (int v : outputs) rows.push_back(m.variables()[v].slot);
  JacobianMethod method;
  const Eigen::MatrixXd J = model_jacobian(m, st, columns, rows, &method);
  const auto N = static_cast<Eigen::Index>(n), M = static_cast<Eigen::Index>(inputs.size()),
             P = static_cast<Eigen::Index>(outputs.size());
  LinearModel lm;
  lm.ss.A = J.topLeftCorner(N, N);
  lm.ss.B = J.topRightCorner(N, M);
  lm.ss.C = J.bottomLeftCorner(P, N);
  lm.ss.D = J.bottomRightCorner(P, M);
  for (int v : m.state_variables()) lm.states.push_back(m.display_name(v));
  for (int v : inputs) lm.inputs.push_back(m.display_name(v));
  for (int v : outputs) lm.outputs.push_back(m.display_name(v));
  lm.method = method.description();
  return lm;
}

}  // namespace clyde::interp
