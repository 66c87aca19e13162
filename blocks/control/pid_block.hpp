// A sampled PID controller with velocity and feedforward terms, the algorithm
// of the Quin DSC-1 (thesis eq. 6-8), every h seconds from the start of a run:
//   e_i = w_i - y_i
//   v_i = Kp e_i + Ki sum_{j<=i} e_j + Kd (e_i - e_{i-1}) - Kv (y_i - y_{i-1})
//         + Kf (w_i - w_{i-1})
//   u_i = v_i limited to [umin, umax]      (the amplifier's range, 6.2.4)
//   drive_i = u_i + offset/kamp           (its output at u = 0 is offset, 6.2.2)
// all held until the next sample. w is the demand, y the measurement. Its
// memory (e_{i-1}, y_{i-1}, w_{i-1} and the sum) is discrete variables, so a
// run that goes on continues from them; at the first sample of a run they
// are their initial values (0, or what `init` sets), so the first difference
// terms are e_1 - e(0), y_1 - yprev(0), w_1 - wprev(0) exactly as eq. 6-8
// reads with the record before the start set to those values.
//
// Windup: the thesis's controller has no anti-windup and neither has this
// one by default (awu = 0): the sum takes every e_i, saturated or not. With
// awu = 1 it integrates conditionally: a sample whose v_i is beyond a limit
// and whose Ki e_i pushes it further leaves the sum (and that term) as it was.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::control {

// What distinguishes `pid` from its presets: the parameters' defaults.
struct PidDefaults {
  double Kp = 1, Ki = 0, Kd = 0, Kv = 0, Kf = 0;
  double h = 0.01;          // s
  double offset = 0;        // V
  double kamp = 1;          // V per unit of u
  double umin = -1e12, umax = 1e12;  // no limit in practice
};

class PidBlock final : public interp::Cloneable<PidBlock> {
 public:
  explicit PidBlock(const PidDefaults& defaults);
  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }
  double sample(double t, interp::BlockValues& values) override;

 protected:
  std::string on_start(interp::BlockValues& values) override;

 private:
  int kp_, ki_, kd_, kv_, kf_, h_, offset_, kamp_, umin_, umax_, awu_;
  int w_, y_;
  int u_, drive_, v_, e_, sum_, yprev_, wprev_;
};

// A block factory for a controller with these defaults, taking no arguments.
interp::BlockFactory pid_factory(std::string name, PidDefaults defaults);

interp::BlockType pid_type();

}  // namespace clyde::blocks::control
