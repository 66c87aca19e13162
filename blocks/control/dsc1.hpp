// `dsc1`: the Quin DSC-1 position controller of thesis chapter 6 as a preset
// of `pid` (pid_block.hpp), with the thesis's numbers as defaults: sampled
// every 1/256 s (6.2.2), Kp = 100 and the other gains 0 (the Kp = 100 runs of
// 6.2.3-6.2.4), the amplifier's offset V_out0 = -0.73 V (6.2.2) and the
// control signal limited to -125..+150, the amplifier's -12..+12 V (6.2.4),
// so that kamp = 24 V / 275 units, the slope of Fig. 6.2 through those ends.
#pragma once

#include "blocks/control/pid_block.hpp"

namespace clyde::blocks::control {

PidDefaults dsc1_defaults();
interp::BlockType dsc1_type();

}  // namespace clyde::blocks::control
