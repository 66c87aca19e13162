// The global evaluation order of a model's statements, across systems and
// blocks: each after the statements writing what it reads. When there is no
// such order, the algebraic loop is reported statement by statement.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "interpreter/compile/model.hpp"

namespace clyde::interp {

struct Schedule {
  std::vector<int> initial;  // INITIAL statements, in order
  std::vector<int> dynamic;  // all others (continuous and discrete), in order
};

// reads[i]: the slots statement i of `m` reads. nullopt after an algebraic
// loop was reported into `diags`.
std::optional<Schedule> schedule(const Model& m, const std::vector<std::vector<uint32_t>>& reads,
                                 Diagnostics& diags);

}  // namespace clyde::interp
