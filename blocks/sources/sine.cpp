#include "blocks/sources/sine.hpp"

#include <cmath>
#include <numbers>

#include "blocks/sources/no_arguments.hpp"

namespace clyde::blocks::sources {
namespace {

class SineBlock final : public interp::Cloneable<SineBlock> {
 public:
  SineBlock() {
    amplitude_ = declare_parameter({.name = "amplitude", .value = 1, .doc = "the peak value about offset"});
    freq_ = declare_parameter({.name = "freq", .unit = "Hz", .value = 1, .min = 0, .doc = "the frequency"});
    phase_ = declare_parameter({.name = "phase", .unit = "rad", .value = 0, .doc = "the phase at t = 0"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the mean value"});
    t_ = declare_time();
    y_ = declare_output({.name = "y", .doc = "offset + amplitude sin(2 pi freq t + phase)",
                         .depends_on = interp::no_inputs()});
    declare_unit({y_});
  }

  void evaluate(int, interp::BlockValues& v) override {
    const double arg = 2 * std::numbers::pi * v.get(freq_) * v.get(t_) + v.get(phase_);
    v.set(y_, v.get(offset_) + v.get(amplitude_) * std::sin(arg));
  }

 private:
  int amplitude_, freq_, phase_, offset_, t_, y_;
};

}  // namespace

interp::BlockType sine_type() {
  return {.name = "sine",
          .summary = "a sine wave: offset + amplitude sin(2 pi freq t + phase)",
          .make = without_arguments<SineBlock>("sine")};
}

}  // namespace clyde::blocks::sources
