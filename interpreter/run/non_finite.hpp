// Why values went non-finite: notes pointing at the first statements (in
// evaluation order) whose values are not finite, with the operation that
// produced the value. Used by solver failures and by `disp`.
#pragma once

#include <vector>

#include "interpreter/compile/model.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

// At most three notes for the values in `slots`: for a parsed statement
// "r = nan: ln(x-1) = nan for x-1 = -0.63 (with x = 0.37)" at its target,
// for a block "the block NAME computed v = inf". Empty when all are finite.
std::vector<Diagnostic> non_finite_notes(const Model& m, const std::vector<double>& slots);

}  // namespace clyde::interp
