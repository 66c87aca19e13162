// A run with forward sensitivities: the model prepared as the simulator
// prepares a fresh run (parameters, initial values, start_run), integrated
// by CVODES with the sensitivity equations (sensitivity_rhs.hpp), and at
// each requested time the chosen variables and their derivatives with
// respect to the chosen parameters. Only for models that qualify
// (sensitivity_check.hpp); the caller checks.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "interpreter/compile/model.hpp"
#include "interpreter/run/run_state.hpp"
#include "interpreter/solvers/integrator.hpp"

namespace clyde::interp {

struct OutputSensitivities {
  Eigen::MatrixXd values;          // (time k, variable q)
  std::vector<Eigen::MatrixXd> d;  // per variable q: (time k, parameter j)
  // Blocks (indices into Model::blocks()) whose units were differenced.
  std::vector<int> differenced_blocks;
  long steps = 0, rhs_evals = 0, sensitivity_rhs_evals = 0;
  std::string failure;  // "" on success
};

// `parameters` and `initial_values` as for Simulator::run; `fitted`: the
// parameters (settable by par) differentiated for; `variables`: any model
// variables; `times` ascending from t0 (repeats allowed); `interrupt`, when
// set, fails the run.
OutputSensitivities output_sensitivities(const Model& m, const SolverSettings& settings,
                                         const Overrides& parameters, const Overrides& initial_values,
                                         const std::vector<int>& fitted, const std::vector<int>& variables,
                                         double t0, const std::vector<double>& times,
                                         const std::atomic<bool>* interrupt = nullptr);

// "central differences of the units of block m" for the blocks of
// differenced_blocks, or "".
std::string differenced_text(const Model& m, const std::vector<int>& blocks);

}  // namespace clyde::interp
