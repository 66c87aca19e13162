// Whether a model's forward sensitivities with respect to chosen parameters
// can be had by integrating s' = (df/dy) s + df/dp with the tapes' AD
// (sensitivity_rhs.hpp): the model must be continuous and smooth over the
// run. A DISCRETE system or sampled block changes values at its samples, a
// block's event, a WHEN's reset or a switching relation (a locked mode)
// makes the sensitivities jump at times that move with the parameters,
// jumps that CVODES does not apply; a native block's parameter has its
// derived constants inside the block (its start()), which the tapes' AD
// does not see. Checked on the model's structure, before any run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interpreter/compile/model.hpp"

namespace clyde::interp {

// Why not (the obstacles, the first three joined by "and", in words for a
// report: "block m has events (the sensitivities would jump at them)"), or nothing when the sensitivities
// with respect to `parameters` (model variables settable by par) can be had.
std::optional<std::string> sensitivity_obstacle(const Model& m, const std::vector<int>& parameters);

}  // namespace clyde::interp
