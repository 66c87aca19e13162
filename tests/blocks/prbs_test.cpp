// prbs and the LFSR behind it: every tap polynomial is primitive (so every
// order gives a maximal-length sequence), the bits repeat after exactly
// 2^n - 1 of them with the two-valued autocorrelation of an m-sequence, the
// seed makes the sequence reproducible, and a run that starts late or goes
// on continues the same sequence.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "blocks/sources/lfsr.hpp"
#include "blocks/sources/prbs.hpp"
#include "tests/blocks/support/sampled_run.hpp"

namespace clyde::test {
namespace {

using blocks::sources::Lfsr;
using blocks::test::made;
using blocks::test::SampledRun;

std::vector<uint64_t> prime_factors(uint64_t m) {
  std::vector<uint64_t> out;
  for (uint64_t q = 2; q * q <= m; ++q)
    if (m % q == 0) {
      out.push_back(q);
      while (m % q == 0) m /= q;
    }
  if (m > 1) out.push_back(m);
  return out;
}

// p is primitive iff x has order exactly 2^n - 1 modulo p.
TEST(Lfsr, EveryTapPolynomialIsPrimitive) {
  for (int n = blocks::sources::kMinLfsrOrder; n <= blocks::sources::kMaxLfsrOrder; ++n) {
    const uint64_t p = blocks::sources::primitive_polynomial(n);
    const uint64_t period = (uint64_t{1} << n) - 1;
    EXPECT_EQ(blocks::sources::x_power_mod(period, p), 1u) << "order " << n;
    for (uint64_t q : prime_factors(period))
      EXPECT_NE(blocks::sources::x_power_mod(period / q, p), 1u) << "order " << n << ", factor " << q;
  }
}

TEST(Lfsr, StepsComeBackAfterThePeriodAndNotBefore) {
  for (int n = 2; n <= 16; ++n) {
    const Lfsr l(n);
    uint64_t r = 1;
    uint64_t steps = 0;
    do {
      r = l.step(r);
      ++steps;
    } while (r != 1 && steps <= l.period());
    EXPECT_EQ(steps, l.period()) << "order " << n;
  }
}

TEST(Lfsr, AJumpIsThatManySteps) {
  const Lfsr l(13);
  uint64_t r = 0x1abc;
  for (uint64_t k = 0; k < 3000; ++k) {
    ASSERT_EQ(l.jump(0x1abc, k), r) << k;
    r = l.step(r);
  }
}

// The bits of a prbs block, one a bit period, sampled at every edge.
std::vector<int> bits_of(SampledRun& r, int count) {
  std::vector<int> out;
  const double tbit = r.at("tbit"), t0 = r.at("tstart"), off = r.at("offset"), a = r.at("amplitude");
  for (int k = 0; k < count; ++k) {
    r.advance_to(t0 + k * tbit);
    const double y = r.at("y");
    EXPECT_TRUE(y == off + a || y == off - a) << y;
    out.push_back(y > off ? 1 : 0);
  }
  return out;
}

TEST(Prbs, RepeatsAfterExactly2ToTheNMinus1BitsWithTheAutocorrelationOfAnMSequence) {
  for (int n : {3, 5, 7, 10}) {
    SampledRun r(made(blocks::sources::prbs_type()));
    r.at("order") = n;
    r.at("tbit") = 0.01;
    r.at("tstart") = 0.5;
    ASSERT_EQ(r.start(0), "");
    const int N = (1 << n) - 1;
    const std::vector<int> b = bits_of(r, 2 * N);
    for (int k = 0; k < N; ++k) ASSERT_EQ(b[k], b[k + N]) << "order " << n << ", bit " << k;
    // No shorter period: the periodic autocorrelation of +-1 is N at lag 0
    // and -1 at every other lag.
    int ones = 0;
    for (int k = 0; k < N; ++k) ones += b[k];
    EXPECT_EQ(ones, (N + 1) / 2) << "order " << n;
    for (int lag = 0; lag < N; ++lag) {
      int c = 0;
      for (int k = 0; k < N; ++k) c += (2 * b[k] - 1) * (2 * b[(k + lag) % N] - 1);
      EXPECT_EQ(c, lag == 0 ? N : -1) << "order " << n << ", lag " << lag;
    }
    // The samples were at the bit edges, exactly.
    ASSERT_EQ(r.sample_times().size(), static_cast<size_t>(2 * N + 1));
    EXPECT_EQ(r.sample_times()[0], 0);
    for (int k = 1; k <= 2 * N; ++k) EXPECT_EQ(r.sample_times()[k], 0.5 + (k - 1) * 0.01);
  }
}

TEST(Prbs, TheSeedMakesItReproducibleAndShiftsTheSequence) {
  auto bits = [](double seed) {
    SampledRun r(made(blocks::sources::prbs_type()));
    r.at("seed") = seed;
    EXPECT_EQ(r.start(0), "");
    return bits_of(r, 127);
  };
  const std::vector<int> a = bits(1), again = bits(1), other = bits(77);
  EXPECT_EQ(a, again);
  EXPECT_NE(a, other);
  // One m-sequence: another seed is the same bits from another place.
  bool shifted = false;
  for (int s = 0; s < 127 && !shifted; ++s) {
    bool same = true;
    for (int k = 0; k < 127 && same; ++k) same = other[k] == a[(k + s) % 127];
    shifted = same;
  }
  EXPECT_TRUE(shifted);
}

TEST(Prbs, ALateStartOrAResumedRunContinuesTheSameSequence) {
  SampledRun whole(made(blocks::sources::prbs_type()));
  whole.at("order") = 9;
  whole.at("seed") = 300;
  whole.at("tbit") = 0.25;
  whole.at("tstart") = 1;
  ASSERT_EQ(whole.start(0), "");
  const std::vector<int> b = bits_of(whole, 1200);

  // A run starting inside bit 1000: the register jumps there.
  SampledRun late(made(blocks::sources::prbs_type()));
  late.at("order") = 9;
  late.at("seed") = 300;
  late.at("tbit") = 0.25;
  late.at("tstart") = 1;
  ASSERT_EQ(late.start(1 + 1000 * 0.25 + 0.1), "");
  EXPECT_EQ(late.at("bit"), 1000);
  EXPECT_EQ(late.at("y") > 0 ? 1 : 0, b[1000]);
  EXPECT_EQ(late.next_sample(), 1 + 1001 * 0.25);
  for (int k = 1001; k < 1200; ++k) {
    late.advance_to(1 + k * 0.25);
    ASSERT_EQ(late.at("y") > 0 ? 1 : 0, b[k]) << k;
  }

  // A sample between edges (as a run that goes on might take) changes nothing.
  const double reg = late.at("reg");
  late.block().sample(1 + 1199 * 0.25 + 0.2, late.values());
  EXPECT_EQ(late.at("reg"), reg);
  EXPECT_EQ(late.at("bit"), 1199);
}

TEST(Prbs, JumpsFarAtOrder32) {
  SampledRun r(made(blocks::sources::prbs_type()));
  r.at("order") = 32;
  r.at("seed") = 12345;
  r.at("tbit") = 1;
  const double period = 4294967295.0;
  ASSERT_EQ(r.start(1e12 + 0.5), "");  // 10^12 bits in: a jump, not a loop
  const double y = r.at("y");
  ASSERT_EQ(r.start(1e12 + period + 0.5), "");
  EXPECT_EQ(r.at("y"), y);
}

TEST(Prbs, TheSeedMustFitTheRegister) {
  SampledRun r(made(blocks::sources::prbs_type()));
  r.at("order") = 4;
  r.at("seed") = 16;
  EXPECT_EQ(r.start(0), "seed must be <= 2^order - 1 (15), not 16");
  r.at("seed") = 15;
  EXPECT_EQ(r.start(0), "");
}

}  // namespace
}  // namespace clyde::test
