// `step`: y = offset before tstart, offset + amplitude from tstart on. A
// sampled block whose one sample after the start is at tstart, so the solver
// stops there and restarts with the new value instead of integrating across
// the jump.
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType step_type();

}  // namespace clyde::blocks::sources
