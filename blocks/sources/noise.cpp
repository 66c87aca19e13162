#include "blocks/sources/noise.hpp"

#include <cmath>
#include <numbers>

#include "blocks/sources/edges.hpp"
#include "blocks/sources/no_arguments.hpp"

namespace clyde::blocks::sources {

namespace {

// SplitMix64's output function (Steele, Lea, Flood 2014): a bijection of
// 64-bit words whose outputs for consecutive inputs pass BigCrush.
uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// 53 random bits as a double in (0, 1): never 0, so the logarithm is finite.
double open_unit(uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

class NoiseBlock final : public interp::Cloneable<NoiseBlock> {
 public:
  NoiseBlock() {
    sigma_ = declare_parameter({.name = "sigma", .value = 1, .min = 0, .doc = "the standard deviation"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "the mean"});
    h_ = declare_parameter({.name = "h", .unit = "s", .value = 0.00390625, .above = 0,
                            .doc = "how long each value is held (1/256 s, the DSC-1's sample interval)"});
    seed_ = declare_parameter({.name = "seed", .value = 1, .min = 0, .max = 4294967295.0, .integer = true,
                               .doc = "which sequence: the same seed gives the same values"});
    tstart_ = declare_parameter({.name = "tstart", .unit = "s", .value = 0, .doc = "the start of the first interval"});
    y_ = declare_discrete({.name = "y", .doc = "offset + sigma n_k over interval k, offset before tstart"});
  }

  void evaluate(int, interp::BlockValues&) override {}
  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    const double t0 = v.get(tstart_), h = v.get(h_);
    const int64_t k = interval_index(t, t0, h);
    if (k < 0) {
      v.set(y_, v.get(offset_));
      return t0;
    }
    v.set(y_, v.get(offset_) + v.get(sigma_) * standard_normal(static_cast<uint64_t>(v.get(seed_)),
                                                               static_cast<uint64_t>(k)));
    return edge(t0, h, k + 1);
  }

 private:
  int sigma_, offset_, h_, seed_, tstart_, y_;
};

}  // namespace

double standard_normal(uint64_t seed, uint64_t k) {
  // Two independent words per interval: the stream of the seed (mixed, so
  // that seeds 1 and 2 are unrelated sequences) at positions 2k and 2k + 1.
  const uint64_t stream = mix(seed ^ 0x6a09e667f3bcc909ULL);
  const double u1 = open_unit(mix(stream + 2 * k)), u2 = open_unit(mix(stream + 2 * k + 1));
  // Box-Muller: one of the pair of independent normals it makes.
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

interp::BlockType noise_type() {
  return {.name = "noise",
          .summary = "seeded Gaussian noise: offset + sigma n_k, each value held for h seconds",
          .make = without_arguments<NoiseBlock>("noise")};
}

}  // namespace clyde::blocks::sources
