// `sine`: y = offset + amplitude sin(2 pi freq t + phase), computed from time.
// Smooth everywhere, so it is not sampled: the solver's error control sees it.
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType sine_type();

}  // namespace clyde::blocks::sources
