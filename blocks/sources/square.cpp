#include "blocks/sources/square.hpp"

#include "blocks/sources/edges.hpp"
#include "blocks/sources/no_arguments.hpp"

namespace clyde::blocks::sources {
namespace {

class SquareBlock final : public interp::Cloneable<SquareBlock> {
 public:
  SquareBlock() {
    amplitude_ = declare_parameter({.name = "amplitude", .value = 1, .doc = "the swing either side of offset"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the mean of the two levels"});
    period_ = declare_parameter({.name = "period", .unit = "s", .value = 1, .above = 0, .doc = "the period"});
    duty_ = declare_parameter({.name = "duty", .value = 0.5, .above = 0, .below = 1,
                               .doc = "the fraction of each period at the upper level"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0,
                                 .doc = "the first rising edge; offset before it"});
    y_ = declare_discrete({.name = "y", .doc = "offset + amplitude, then offset - amplitude, each period"});
  }

  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    const double period = v.get(period_);
    const PeriodicPhase p = periodic_phase(t, v.get(tstart_), period, v.get(duty_) * period);
    const double a = v.get(amplitude_);
    v.set(y_, v.get(offset_) + (p.level == PeriodicPhase::Before ? 0 : p.level == PeriodicPhase::High ? a : -a));
    return p.next;
  }

 private:
  int amplitude_, offset_, period_, duty_, tstart_, y_;
};

}  // namespace

interp::BlockType square_type() {
  return {.name = "square",
          .summary = "a square wave: offset +- amplitude, duty fraction high, from tstart on",
          .make = without_arguments<SquareBlock>("square")};
}

}  // namespace clyde::blocks::sources
