// noise: held over each interval and changed exactly at its edges, the same
// values for the same seed whatever instant a run starts at, other values
// for another seed, and standard normal in distribution (mean, variance,
// the tails, no correlation between neighbours) over a long sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/sources/noise.hpp"
#include "tests/blocks/support/sampled_run.hpp"

namespace clyde::test {
namespace {

using blocks::sources::standard_normal;
using blocks::test::made;
using blocks::test::SampledRun;

TEST(Noise, HoldsEachValueOverItsIntervalAndChangesAtTheEdges) {
  SampledRun r(made(blocks::sources::noise_type()));
  r.at("sigma") = 0.5;
  r.at("offset") = 2;
  r.at("h") = 0.25;
  r.at("tstart") = 1;
  r.at("seed") = 7;
  ASSERT_EQ(r.start(0), "");
  EXPECT_EQ(r.at("y"), 2);  // before tstart: the offset
  EXPECT_EQ(r.next_sample(), 1);
  for (int k = 0; k < 8; ++k) {
    const double expected = 2 + 0.5 * standard_normal(7, static_cast<uint64_t>(k));
    r.advance_to(1 + 0.25 * k);
    EXPECT_EQ(r.at("y"), expected) << k;
    r.advance_to(1 + 0.25 * k + 0.2);
    EXPECT_EQ(r.at("y"), expected) << k;
    EXPECT_EQ(r.next_sample(), 1 + 0.25 * (k + 1));
  }
}

TEST(Noise, TheSeedMakesItReproducibleAndALateStartGivesThatIntervalsValue) {
  SampledRun a(made(blocks::sources::noise_type())), late(made(blocks::sources::noise_type()));
  a.at("h") = late.at("h") = 0.1;
  ASSERT_EQ(a.start(0), "");
  ASSERT_EQ(late.start(3.05), "");  // inside interval 30
  a.advance_to(3.05);
  EXPECT_EQ(late.at("y"), a.at("y"));
  EXPECT_EQ(late.at("y"), standard_normal(1, 30));
  EXPECT_EQ(late.next_sample(), a.next_sample());
  int same = 0;
  for (uint64_t k = 0; k < 1000; ++k) same += standard_normal(1, k) == standard_normal(2, k);
  EXPECT_EQ(same, 0);
}

TEST(Noise, IsStandardNormalAndUncorrelated) {
  // 10^6 values: the mean's standard error is 1e-3, the variance's 1.4e-3;
  // bounds at about 4 of them. The tail fractions beyond 1, 2 and 3 are
  // 0.31731, 0.04550, 0.0026998 (erfc(k/sqrt 2)).
  const int n = 1000000;
  double sum = 0, squares = 0, lag1 = 0, previous = 0;
  int beyond[3] = {0, 0, 0};
  for (int k = 0; k < n; ++k) {
    const double x = standard_normal(12345, static_cast<uint64_t>(k));
    sum += x;
    squares += x * x;
    lag1 += x * previous;
    previous = x;
    for (int j = 0; j < 3; ++j) beyond[j] += std::fabs(x) > j + 1;
  }
  EXPECT_NEAR(sum / n, 0, 4e-3);
  EXPECT_NEAR(squares / n, 1, 6e-3);
  EXPECT_NEAR(lag1 / n, 0, 4e-3);
  const double tails[3] = {0.31731, 0.04550, 0.0026998};
  for (int j = 0; j < 3; ++j) {
    const double p = tails[j], se = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(beyond[j]) / n, p, 4 * se) << "beyond " << j + 1;
  }
}

}  // namespace
}  // namespace clyde::test
