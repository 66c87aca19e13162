// `square`: a square wave from tstart on, offset + amplitude for the first
// duty fraction of each period and offset - amplitude for the rest; offset
// before tstart. Sampled exactly at its edges (tstart + k period and
// tstart + (k + duty) period), holding y between them, so the solver
// restarts at every edge and never integrates across one.
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType square_type();

}  // namespace clyde::blocks::sources
