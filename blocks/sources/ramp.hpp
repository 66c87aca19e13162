// `ramp`: y = offset before tstart, offset + slope (t - tstart) from tstart
// on. Computed from time (it is continuous), and sampled once at tstart so
// that the solver stops at the kink and does not step across it.
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType ramp_type();

}  // namespace clyde::blocks::sources
