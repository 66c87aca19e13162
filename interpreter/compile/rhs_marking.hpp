// Which statements the right-hand side needs: those the derivatives depend
// on through continuous statements (discrete outputs are held between
// samples). They go to the right-hand-side tape; the rest of the continuous
// statements only to the tape run at communication points.
#pragma once

#include <cstdint>
#include <vector>

#include "interpreter/compile/model.hpp"

namespace clyde::interp {

// Per statement of `m`, 1 when the derivatives or the WHEN conditions need
// it. Uses m.order() and m.derivative_slots(); reads[i]: the slots statement
// i reads; condition_reads: the slots the WHEN conditions read.
std::vector<char> mark_rhs(const Model& m, const std::vector<std::vector<uint32_t>>& reads,
                           const std::vector<uint32_t>& condition_reads = {});

}  // namespace clyde::interp
