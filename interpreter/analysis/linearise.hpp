// A model linearised about its initial values and parameters between chosen
// inputs and outputs: A, B, C, D from the Jacobian of the continuous part
// (run/jacobian.hpp), discrete states held at their initial values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interpreter/analysis/linear_model.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/run/run_state.hpp"

namespace clyde::interp {

// `inputs` are variables a run holds fixed (ModelVariable::settable_by_par:
// parameters and free inputs), `outputs` any variables the model computes
// or holds (indices into Model::variables()). Nothing, with `why`, when the
// model cannot start at that point (a block refusing its parameters).
std::optional<LinearModel> linearise(const Model& m, const Overrides& parameters,
                                     const Overrides& initial_values,
                                     const std::vector<int>& inputs,
                                     const std::vector<int>& outputs, std::string& why);

// The model's run state at the point linearise() uses: prepared at t = 0
// from the settings, its modes decided there, every tape evaluated. Empty
// `why` on success.
RunState operating_point(const Model& m, const Overrides& parameters,
                         const Overrides& initial_values, std::string& why);

}  // namespace clyde::interp
