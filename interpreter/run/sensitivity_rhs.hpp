// A model's forward-sensitivity equations for CVODES (solvers/
// cvodes_sensitivity.hpp): s_j' = (df/dy) s_j + df/dp_j, computed exactly as
// one directional derivative of the right-hand-side tape over dual numbers
// (compile/dual_tape.hpp), direction j seeding the states with s_j and
// parameter j with 1, up to kDualWidth parameters a pass. A parameter's
// derived constants (the per-run tape's results) carry its derivative too:
// the per-run tape is run over the duals once, and its tangents seed every
// pass. The same seeds through the output tape give the outputs'
// sensitivities, dy_out/dp = (dh/dx) s + dh/dp, at stored points. Block
// units without a Jacobian of their own are differenced centrally (as for
// the Newton matrix, but to 1e-11 rather than 1e-8); differenced_blocks()
// names them. The model must qualify (sensitivity_check.hpp).
#pragma once

#include <array>
#include <vector>

#include "interpreter/compile/dual_tape.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/solvers/cvodes_sensitivity.hpp"

namespace clyde::interp {

class ModelSensitivity final : public SensitivityProblem {
 public:
  // `st` prepared for the run (prepare_run); `parameters`: model variables
  // settable by par. `interrupt`, when set, fails the next evaluation.
  ModelSensitivity(const Model& m, RunState& st, const std::vector<int>& parameters,
                   const std::atomic<bool>* interrupt = nullptr);

  int rhs(double t, const double* y, double* ydot) override { return ode_.rhs(t, y, ydot); }
  JacobianOffer jacobian_offer() override { return {true, 0, 0}; }
  int jacobian(double t, const double* y, const JacobianView& out) override { return ode_.jacobian(t, y, out); }
  int sensitivity_rhs(double t, const double* y, const double* const* s, double* const* sdot) override;

  // The states' sensitivities at the start (np arrays of n): the per-run
  // tape's tangents of the state slots, 0 where nothing derives them.
  std::vector<double> initial() const;

  // At (t, y) with sensitivities s: the values of `slots` (after the
  // right-hand-side and output tapes) into values, and their derivatives
  // with respect to parameter j into d(r, j).
  void outputs(double t, const double* y, const double* const* s, const std::vector<uint32_t>& slots,
               std::vector<double>& values, Eigen::MatrixXd& d);

  // Blocks (indices into Model::blocks()) whose units were differenced.
  const std::vector<int>& differenced_blocks() const { return differenced_; }
  long sensitivity_calls = 0;

 private:
  // Loads the slots' values and pass `pass`'s seeds, with the states at y
  // and their tangents from s.
  void seed(size_t pass, double t, const double* y, const double* const* s);
  void note_differenced();

  const Model& m_;
  RunState& st_;
  ModelOde ode_;
  size_t np_;
  // Per pass: the slots the per-run tape moves, with their tangents.
  struct Seed {
    uint32_t slot;
    std::array<double, kDualWidth> d;
  };
  std::vector<std::vector<Seed>> seeds_;
  std::vector<DualValue> s_;
  CallDerivatives calls_;
  std::vector<int> differenced_;
};

}  // namespace clyde::interp
