#include "blocks/sources/step.hpp"

#include <limits>

#include "blocks/sources/no_arguments.hpp"

namespace clyde::blocks::sources {
namespace {

class StepBlock final : public interp::Cloneable<StepBlock> {
 public:
  StepBlock() {
    amplitude_ = declare_parameter({.name = "amplitude", .value = 1, .doc = "the height of the step"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the value before the step"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0, .doc = "the time of the step"});
    y_ = declare_discrete({.name = "y", .doc = "offset before tstart, offset + amplitude from tstart on"});
  }

  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    const double t0 = v.get(tstart_);
    v.set(y_, v.get(offset_) + (t < t0 ? 0 : v.get(amplitude_)));
    return t < t0 ? t0 : std::numeric_limits<double>::infinity();
  }

 private:
  int amplitude_, offset_, tstart_, y_;
};

}  // namespace

interp::BlockType step_type() {
  return {.name = "step",
          .summary = "a step: offset, then offset + amplitude from tstart on",
          .make = without_arguments<StepBlock>("step")};
}

}  // namespace clyde::blocks::sources
