// Derivatives of a model's continuous part at one point: what linearisation
// (A, B, C, D) and the implicit solvers' Newton iterations need. Parsed
// statements are differentiated exactly (forward-mode automatic
// differentiation of the tapes); a native block without a Jacobian of its
// own by carefully stepped differences of its units; and the method used is
// reported, for `disp linear` and `disp solver`.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "interpreter/compile/model.hpp"
#include "interpreter/run/run_state.hpp"

namespace clyde::interp {

// How a Jacobian was obtained.
struct JacobianMethod {
  bool tape_ad = false;                      // some columns came from the tapes by AD
  std::vector<std::string> differenced;      // what was differenced: block names, "parameter k"
  // "automatic differentiation of the tapes; central differences for
  // block beam (springbeam)"
  std::string description() const;
};

// d slots[rows[i]] / d slots[columns[j]] at the point held in `st` (a run
// state after prepare_run() or a run: slots consistent with its per-run,
// rhs and rest tapes, modes locked as they are). A column is the slot of a
// continuous state, of the time, or of a parameter or free input (whose
// change the per-run tape and the blocks' start() see); a row is any slot
// the tapes compute (a derivative, an output, an auxiliary). `st` is left
// as it was.
Eigen::MatrixXd model_jacobian(const Model& m, RunState& st, std::span<const uint32_t> columns,
                               std::span<const uint32_t> rows, JacobianMethod* method = nullptr);

}  // namespace clyde::interp
