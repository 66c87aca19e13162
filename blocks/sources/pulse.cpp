#include "blocks/sources/pulse.hpp"

#include "blocks/sources/edges.hpp"
#include "blocks/sources/no_arguments.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::blocks::sources {
namespace {

class PulseBlock final : public interp::Cloneable<PulseBlock> {
 public:
  PulseBlock() {
    amplitude_ = declare_parameter({.name = "amplitude", .value = 1, .doc = "the height of each pulse"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the value between pulses"});
    period_ = declare_parameter({.name = "period", .unit = "s", .value = 1, .above = 0,
                                 .doc = "the time from one pulse's start to the next's"});
    width_ = declare_parameter({.name = "width", .unit = "s", .value = 0.5, .above = 0,
                                .doc = "the length of each pulse (< period)"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0, .doc = "the start of the first pulse"});
    y_ = declare_discrete({.name = "y", .doc = "offset + amplitude during a pulse, offset otherwise"});
  }

  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    const PeriodicPhase p = periodic_phase(t, v.get(tstart_), v.get(period_), v.get(width_));
    v.set(y_, v.get(offset_) + (p.level == PeriodicPhase::High ? v.get(amplitude_) : 0));
    return p.next;
  }

 protected:
  std::string on_start(interp::BlockValues& v) override {
    if (!(v.get(width_) < v.get(period_)))
      return "width must be < period (" + interp::format_number(v.get(period_)) + "), not " +
             interp::format_number(v.get(width_));
    return "";
  }

 private:
  int amplitude_, offset_, period_, width_, tstart_, y_;
};

}  // namespace

interp::BlockType pulse_type() {
  return {.name = "pulse",
          .summary = "a pulse train: offset + amplitude for width seconds each period, from tstart on",
          .make = without_arguments<PulseBlock>("pulse")};
}

}  // namespace clyde::blocks::sources
