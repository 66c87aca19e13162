#include "blocks/control/dsc1.hpp"

namespace clyde::blocks::control {

PidDefaults dsc1_defaults() {
  return {.Kp = 100, .Ki = 0, .Kd = 0, .Kv = 0, .Kf = 0,
          .h = 1.0 / 256, .offset = -0.73, .kamp = 24.0 / 275, .umin = -125, .umax = 150};
}

interp::BlockType dsc1_type() {
  return {.name = "dsc1",
          .summary = "the Quin DSC-1 controller of thesis ch. 6: pid sampled at 256 Hz, u limited to "
                     "-125..+150, offset -0.73 V",
          .make = pid_factory("dsc1", dsc1_defaults())};
}

}  // namespace clyde::blocks::control
