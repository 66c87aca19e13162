#include "blocks/sources/prbs.hpp"

#include <cstdint>
#include <string>

#include "blocks/sources/edges.hpp"
#include "blocks/sources/lfsr.hpp"
#include "blocks/sources/no_arguments.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::blocks::sources {
namespace {

class PrbsBlock final : public interp::Cloneable<PrbsBlock> {
 public:
  PrbsBlock() {
    amplitude_ = declare_parameter({.name = "amplitude", .value = 1, .doc = "the swing either side of offset"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the mean of the two levels"});
    tbit_ = declare_parameter({.name = "tbit", .unit = "s", .value = 1, .above = 0, .doc = "the length of one bit"});
    order_ = declare_parameter({.name = "order", .value = 7, .min = kMinLfsrOrder, .max = kMaxLfsrOrder,
                                .integer = true, .doc = "the register's length n: the bits repeat after 2^n - 1"});
    seed_ = declare_parameter({.name = "seed", .value = 1, .min = 1, .max = 4294967295.0, .integer = true,
                               .doc = "the register's first value (< 2^order)"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0, .doc = "the start of the first bit"});
    y_ = declare_discrete({.name = "y", .doc = "offset + amplitude for a 1 bit, offset - amplitude for a 0"});
    reg_ = declare_discrete({.name = "reg", .value = 0, .doc = "the register of the current bit (0 before tstart)",
                             .output = false});
    bit_ = declare_discrete({.name = "bit", .value = -1, .doc = "the index of the current bit from 0 (-1 before tstart)",
                             .output = false});
  }

  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    const double t0 = v.get(tstart_), tbit = v.get(tbit_);
    const int64_t k = interval_index(t, t0, tbit);
    if (k < 0) {
      v.set(y_, v.get(offset_));
      v.set(reg_, 0);
      v.set(bit_, -1);
      return t0;
    }
    const Lfsr lfsr(static_cast<int>(v.get(order_)));
    const double held = v.get(reg_), held_bit = v.get(bit_);
    // Go on from the register held when it is the register of an earlier bit
    // of this sequence (the next edge, or a run that goes on); otherwise
    // (a new run, a changed order) start from the seed.
    const bool valid = held >= 1 && held <= static_cast<double>(lfsr.period()) && held_bit >= 0 &&
                       held_bit <= static_cast<double>(k);
    const uint64_t reg = valid ? lfsr.jump(static_cast<uint64_t>(held), static_cast<uint64_t>(k) -
                                                                             static_cast<uint64_t>(held_bit))
                               : lfsr.jump(static_cast<uint64_t>(v.get(seed_)), static_cast<uint64_t>(k));
    v.set(reg_, static_cast<double>(reg));
    v.set(bit_, static_cast<double>(k));
    v.set(y_, v.get(offset_) + (lfsr.bit(reg) ? v.get(amplitude_) : -v.get(amplitude_)));
    return edge(t0, tbit, k + 1);
  }

 protected:
  std::string on_start(interp::BlockValues& v) override {
    const double limit = static_cast<double>(Lfsr(static_cast<int>(v.get(order_))).period());
    if (v.get(seed_) > limit)
      return "seed must be <= 2^order - 1 (" + interp::format_number(limit) + "), not " +
             interp::format_number(v.get(seed_));
    return "";
  }

 private:
  int amplitude_, offset_, tbit_, order_, seed_, tstart_, y_, reg_, bit_;
};

}  // namespace

interp::BlockType prbs_type() {
  return {.name = "prbs",
          .summary = "a pseudo-random binary sequence: offset +- amplitude, bits of tbit from a seeded "
                     "maximal-length LFSR",
          .make = without_arguments<PrbsBlock>("prbs")};
}

}  // namespace clyde::blocks::sources
