// The `dcmotor` block: a DC motor with an inertia load, viscous and Coulomb
// friction and real sticking (thesis eq. 6-1):
//   a0 y'' + a1 y' + a2 y = u - F,
// F = f1 while it turns forwards (speed w > 0), -f2 backwards, and, while
// it is stuck (w = 0 and the drive u - a2 y inside the static band
// [-f2, f1]), exactly the drive, so that it stays at rest. The mode
// (forwards, stuck, backwards) is a discrete variable changed only at
// events, located by the solver on switching functions: the speed while
// moving; drive - f1 (rising: breaks away forwards) and drive + f2
// (falling: backwards) while stuck. No smoothing, no chattering, no tiny
// steps at zero speed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

class DcMotorBlock final : public interp::Cloneable<DcMotorBlock> {
 public:
  DcMotorBlock();
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args, std::string& error);

  void evaluate(int unit, interp::BlockValues& v) override;
  bool on_event(const interp::BlockEvent& event, interp::BlockValues& v) override;

  // Values of `mode`.
  static constexpr double kForwards = 1, kStuck = 0, kBackwards = -1;

 private:
  double drive(const interp::BlockValues& v) const { return v.get(u_) - v.get(a2_) * v.get(y_); }

  int a0_, a1_, a2_, f1_, f2_;
  int u_, y_, w_;
  int mode_, stuck_;
  int friction_, speed_switch_, forward_switch_, backward_switch_;
};

}  // namespace clyde::blocks
