#include "blocks/sources/ramp.hpp"

#include <algorithm>
#include <limits>

#include "blocks/sources/no_arguments.hpp"

namespace clyde::blocks::sources {
namespace {

class RampBlock final : public interp::Cloneable<RampBlock> {
 public:
  RampBlock() {
    slope_ = declare_parameter({.name = "slope", .unit = "1/s", .value = 1,
                                .doc = "the rise of y a second from tstart on"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the value before tstart"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0, .doc = "the time the ramp starts"});
    t_ = declare_time();
    y_ = declare_output({.name = "y", .doc = "offset + slope max(0, t - tstart)",
                         .depends_on = interp::no_inputs()});
    declare_unit({y_});
  }

  void evaluate(int, interp::BlockValues& v) override {
    v.set(y_, v.get(offset_) + v.get(slope_) * std::max(0.0, v.get(t_) - v.get(tstart_)));
  }

  // Nothing to hold: the sample only makes tstart a point the solver stops at.
  bool sampled() const override { return true; }
  double sample(double t, interp::BlockValues& v) override {
    return t < v.get(tstart_) ? v.get(tstart_) : std::numeric_limits<double>::infinity();
  }

 private:
  int slope_, offset_, tstart_, t_, y_;
};

}  // namespace

interp::BlockType ramp_type() {
  return {.name = "ramp",
          .summary = "a ramp: offset, then rising by slope a second from tstart on",
          .make = without_arguments<RampBlock>("ramp")};
}

}  // namespace clyde::blocks::sources
