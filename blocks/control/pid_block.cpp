#include "blocks/control/pid_block.hpp"

#include <algorithm>

#include "interpreter/text/number_format.hpp"

namespace clyde::blocks::control {

PidBlock::PidBlock(const PidDefaults& d) {
  kp_ = declare_parameter({.name = "Kp", .value = d.Kp, .doc = "proportional gain, on e_i"});
  ki_ = declare_parameter({.name = "Ki", .value = d.Ki, .doc = "integral gain, on the sum of e_j to i"});
  kd_ = declare_parameter({.name = "Kd", .value = d.Kd, .doc = "derivative gain, on e_i - e_(i-1)"});
  kv_ = declare_parameter({.name = "Kv", .value = d.Kv, .doc = "velocity feedback gain, on -(y_i - y_(i-1))"});
  kf_ = declare_parameter({.name = "Kf", .value = d.Kf, .doc = "feedforward gain, on w_i - w_(i-1)"});
  h_ = declare_parameter({.name = "h", .unit = "s", .value = d.h, .above = 0, .doc = "the sampling interval"});
  offset_ = declare_parameter({.name = "offset", .unit = "V", .value = d.offset,
                               .doc = "the amplifier's output at u = 0 (V_out0)"});
  kamp_ = declare_parameter({.name = "kamp", .unit = "V", .value = d.kamp, .above = 0,
                             .doc = "the amplifier's volts per unit of u"});
  umin_ = declare_parameter({.name = "umin", .value = d.umin, .doc = "the lower limit of u"});
  umax_ = declare_parameter({.name = "umax", .value = d.umax, .doc = "the upper limit of u (> umin)"});
  awu_ = declare_parameter({.name = "awu", .value = 0, .min = 0, .max = 1, .integer = true,
                            .doc = "1: no integration while saturated further (default 0: none, as the thesis)"});
  w_ = declare_input({.name = "w", .value = 0, .doc = "the demand"});
  y_ = declare_input({.name = "y", .doc = "the measured output"});
  u_ = declare_discrete({.name = "u", .doc = "the control signal, limited to [umin, umax]"});
  drive_ = declare_discrete({.name = "drive", .doc = "u + offset/kamp: the amplifier's output in units of u"});
  v_ = declare_discrete({.name = "v", .doc = "the control signal before the limits"});
  e_ = declare_discrete({.name = "e", .doc = "w - y at the last sample (e_(i-1) at the next)"});
  sum_ = declare_discrete({.name = "sum", .doc = "the sum of e_j to the last sample", .output = false});
  yprev_ = declare_discrete({.name = "yprev", .doc = "y at the last sample", .output = false});
  wprev_ = declare_discrete({.name = "wprev", .doc = "w at the last sample", .output = false});
}

std::string PidBlock::on_start(interp::BlockValues& v) {
  if (!(v.get(umin_) < v.get(umax_)))
    return "umin must be < umax (" + interp::format_number(v.get(umax_)) + "), not " +
           interp::format_number(v.get(umin_));
  return "";
}

double PidBlock::sample(double t, interp::BlockValues& v) {
  const double w = v.get(w_), y = v.get(y_), e = w - y;
  const double ki = v.get(ki_), umin = v.get(umin_), umax = v.get(umax_);
  double sum = v.get(sum_) + e;
  double out = v.get(kp_) * e + ki * sum + v.get(kd_) * (e - v.get(e_)) - v.get(kv_) * (y - v.get(yprev_)) +
               v.get(kf_) * (w - v.get(wprev_));
  if (v.get(awu_) == 1 && ((out > umax && ki * e > 0) || (out < umin && ki * e < 0))) {
    sum -= e;
    out -= ki * e;
  }
  const double u = std::clamp(out, umin, umax);
  v.set(v_, out);
  v.set(u_, u);
  v.set(drive_, u + v.get(offset_) / v.get(kamp_));
  v.set(e_, e);
  v.set(sum_, sum);
  v.set(yprev_, y);
  v.set(wprev_, w);
  return t + v.get(h_);
}

interp::BlockFactory pid_factory(std::string name, PidDefaults defaults) {
  return [name, defaults](const std::vector<std::string>& args, std::string& error) -> std::unique_ptr<interp::Block> {
    if (!args.empty()) {
      error = name + " takes no arguments; set its parameters with par";
      return nullptr;
    }
    return std::make_unique<PidBlock>(defaults);
  };
}

interp::BlockType pid_type() {
  return {.name = "pid",
          .summary = "a sampled PID controller with velocity feedback and feedforward (thesis eq. 6-8)",
          .make = pid_factory("pid", PidDefaults{})};
}

}  // namespace clyde::blocks::control
