// `pulse`: a pulse train from tstart on, offset + amplitude for `width`
// seconds from each tstart + k period, offset otherwise. Sampled exactly at
// its edges, holding y between them.
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType pulse_type();

}  // namespace clyde::blocks::sources
