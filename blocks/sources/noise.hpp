// `noise`: seeded Gaussian noise held over sample intervals, for noisy
// measurements in scripts: offset + sigma n_k from tstart + k h to tstart +
// (k+1) h, n_k standard normal. n_k is a function of (seed, k) alone (a
// counter-based generator: SplitMix64 of seed and k, then Box-Muller), so
// the same parameters give the same values whatever the solver does, a run
// that starts late or goes on gives each interval its own value, and no
// state is carried between samples.
#pragma once

#include <cstdint>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

interp::BlockType noise_type();

// The standard normal value of interval k of sequence `seed`.
double standard_normal(uint64_t seed, uint64_t k);

}  // namespace clyde::blocks::sources
