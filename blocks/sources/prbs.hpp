// `prbs`: a pseudo-random binary sequence from tstart on, offset + amplitude
// for a 1 bit and offset - amplitude for a 0, each bit lasting tbit; offset
// before tstart. The bits are the output of a maximal-length LFSR of order
// `order` (lfsr.hpp: Galois form, primitive polynomial of that order), so
// they repeat after exactly 2^order - 1 bits, and the register starts at
// `seed`: the same parameters give the same sequence. The register and the
// index of its bit are discrete variables: a run that goes on (`simu cont`)
// continues the sequence where it was, and a sample at any time, not only at
// an edge, gives the bit of that time (jumping the register there).
#pragma once

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType prbs_type();

}  // namespace clyde::blocks::sources
