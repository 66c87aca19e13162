#include "blocks/motor/dc_motor.hpp"

namespace clyde::blocks {

using interp::BlockValues;

DcMotorBlock::DcMotorBlock() {
  // The defaults are the thesis's theta = [0.8 3 0.5 26 10] (section 6.2.3),
  // in the units of its control signal; in SI the drive is a torque (N m).
  a0_ = declare_parameter({.name = "a0", .unit = "kg m^2", .value = 0.8, .above = 0,
                           .doc = "inertia of the motor and its load"});
  a1_ = declare_parameter({.name = "a1", .unit = "N m s/rad", .value = 3, .min = 0,
                           .doc = "viscous friction"});
  a2_ = declare_parameter({.name = "a2", .unit = "N m/rad", .value = 0.5, .min = 0,
                           .doc = "stiffness (the thesis's term in y; usually 0)"});
  f1_ = declare_parameter({.name = "f1", .unit = "N m", .value = 26, .min = 0,
                           .doc = "Coulomb friction turning forwards, and the forward breakaway drive"});
  f2_ = declare_parameter({.name = "f2", .unit = "N m", .value = 10, .min = 0,
                           .doc = "Coulomb friction turning backwards, and the backward breakaway drive"});
  u_ = declare_input({.name = "u", .unit = "N m", .value = 0, .doc = "drive (control signal)"});
  y_ = declare_state({.name = "y", .unit = "rad", .doc = "angle", .derivative = "dy"});
  w_ = declare_state({.name = "w", .unit = "rad/s", .doc = "speed", .derivative = "dw"});
  mode_ = declare_discrete({.name = "mode", .value = kStuck,
                            .doc = "1 turning forwards, 0 stuck, -1 turning backwards",
                            .output = false});
  stuck_ = declare_discrete({.name = "stuck", .value = 1, .doc = "1 while stuck, else 0"});
  friction_ = declare_output({.name = "friction", .unit = "N m",
                              .doc = "friction torque: f1, -f2, or the drive while stuck"});
  speed_switch_ = declare_switch({.name = "sw_speed", .unit = "rad/s",
                                  .doc = "the speed while turning (1 while stuck)"});
  forward_switch_ = declare_switch({.name = "sw_fwd", .unit = "N m",
                                    .doc = "drive - f1 while stuck (-1 while turning)"});
  backward_switch_ = declare_switch({.name = "sw_bwd", .unit = "N m",
                                     .doc = "drive + f2 while stuck (1 while turning)"});
  declare_unit({derivative_of(y_), derivative_of(w_), friction_, speed_switch_, forward_switch_,
                backward_switch_});
}

std::unique_ptr<interp::Block> DcMotorBlock::make(const std::vector<std::string>& args,
                                                  std::string& error) {
  if (!args.empty()) {
    error = "dcmotor takes no arguments; set a0, a1, a2, f1 and f2 with par";
    return nullptr;
  }
  return std::make_unique<DcMotorBlock>();
}

void DcMotorBlock::evaluate(int, BlockValues& v) {
  const double d = drive(v), w = v.get(w_), mode = v.get(mode_);
  double friction = 0;
  if (mode == kStuck) {
    // Held at rest: the friction takes the drive, the speed stays exactly 0.
    friction = d;
    v.set(derivative_of(w_), 0);
    v.set(speed_switch_, 1);
    v.set(forward_switch_, d - v.get(f1_));
    v.set(backward_switch_, d + v.get(f2_));
  } else {
    friction = mode == kForwards ? v.get(f1_) : -v.get(f2_);
    v.set(derivative_of(w_), (d - friction - v.get(a1_) * w) / v.get(a0_));
    v.set(speed_switch_, w);
    v.set(forward_switch_, -1);
    v.set(backward_switch_, 1);
  }
  v.set(derivative_of(y_), w);
  v.set(friction_, friction);
}

// The mode from the values: a crossing of the speed stops the motor there
// (speed exactly 0); a crossing of a breakaway switch starts it. At zero
// speed the drive decides, the band's edges belonging to the mode the
// motor is in, so that a decision taken at a crossing is kept when the
// model is evaluated again at the same instant. This runs at the start, at
// samples and after resets too: a controller's step may push the drive out
// of the band (or a reset set the speed).
bool DcMotorBlock::on_event(const interp::BlockEvent& event, BlockValues& v) {
  bool changed = false;
  double mode = v.get(mode_), w = v.get(w_);
  for (const auto& [var, dir] : event.crossed) {
    if (var == speed_switch_ && mode != kStuck) {
      w = 0;
      if (v.get(w_) != 0) {
        v.set(w_, 0);
        changed = true;
      }
    }
    if (var == forward_switch_ && dir > 0 && mode == kStuck) mode = kForwards;
    if (var == backward_switch_ && dir < 0 && mode == kStuck) mode = kBackwards;
  }
  const double d = drive(v), f1 = v.get(f1_), f2 = v.get(f2_);
  if (w > 0) {
    mode = kForwards;
  } else if (w < 0) {
    mode = kBackwards;
  } else if (!(mode == kForwards && d >= f1) && !(mode == kBackwards && d <= -f2)) {
    mode = d > f1 ? kForwards : d < -f2 ? kBackwards : kStuck;
  }
  if (mode != v.get(mode_)) {
    v.set(mode_, mode);
    changed = true;
  }
  const double stuck = mode == kStuck ? 1 : 0;
  if (stuck != v.get(stuck_)) {
    v.set(stuck_, stuck);
    changed = true;
  }
  return changed;
}

}  // namespace clyde::blocks
