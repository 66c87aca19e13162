// pid and dsc1 (thesis eq. 6-8): the output sequence against values worked
// by hand, the first sample's previous values (the discrete variables'
// initial values), saturation to [umin, umax] with the amplifier's offset,
// windup with and without the conditional-integration option, the sampling
// instants, and a controller whose memory is copied going on exactly as the
// original (what a resumed run relies on).
#include <gtest/gtest.h>

#include <vector>

#include "blocks/control/dsc1.hpp"
#include "blocks/control/pid_block.hpp"
#include "tests/blocks/support/sampled_run.hpp"

namespace clyde::test {
namespace {

using blocks::test::made;
using blocks::test::SampledRun;

// One sample with demand w and measurement y: the u it holds.
double sample(SampledRun& r, double t, double w, double y) {
  r.at("w") = w;
  r.at("y") = y;
  r.block().sample(t, r.values());
  return r.at("u");
}

SampledRun pid() {
  SampledRun r(made(blocks::control::pid_type()));
  r.at("Kp") = 2;
  r.at("Ki") = 0.5;
  r.at("Kd") = 1;
  r.at("Kv") = 0.25;
  r.at("Kf") = 0.5;
  r.at("umin") = -10;
  r.at("umax") = 10;
  r.at("y") = 0;
  return r;
}

TEST(Pid, TheSequenceOfEquation6_8) {
  SampledRun r = pid();
  ASSERT_EQ(r.block().start(r.values()), "");
  // e_0 = y_0 = w_0 = 0 and the sum 0: the discrete variables' initial values.
  // i = 1: e = 1, sum = 1:      2(1) + 0.5(1) + 1(1 - 0) - 0.25(0 - 0) + 0.5(1 - 0) = 4
  EXPECT_EQ(sample(r, 0, 1, 0), 4);
  // i = 2: e = 0.5, sum = 1.5:  1 + 0.75 + (0.5 - 1) - 0.25(0.5 - 0) + 0.5(1 - 1) = 1.125
  EXPECT_EQ(sample(r, 0.01, 1, 0.5), 1.125);
  // i = 3: e = 1.25, sum = 2.75: 2.5 + 1.375 + 0.75 - 0.25(0.25) + 0.5(1) = 5.0625
  EXPECT_EQ(sample(r, 0.02, 2, 0.75), 5.0625);
  // i = 4: e = -0.5, sum = 2.25: -1 + 1.125 - 1.75 - 0.25(1.75) + 0 = -2.0625
  EXPECT_EQ(sample(r, 0.03, 2, 2.5), -2.0625);
  EXPECT_EQ(r.at("e"), -0.5);
  EXPECT_EQ(r.at("sum"), 2.25);
  EXPECT_EQ(r.at("yprev"), 2.5);
  EXPECT_EQ(r.at("wprev"), 2);
  EXPECT_EQ(r.at("drive"), -2.0625);  // offset 0
}

TEST(Pid, TheFirstSampleDiffersFromTheInitialValues) {
  SampledRun r(made(blocks::control::pid_type()));
  r.at("Kp") = 0;
  r.at("Kd") = 1;
  r.at("Kv") = 1;
  r.at("Kf") = 1;
  r.at("e") = 0.25;  // as `init` would set them
  r.at("yprev") = 0.5;
  r.at("wprev") = 1;
  ASSERT_EQ(r.block().start(r.values()), "");
  // e = 1: (1 - 0.25) - (1 - 0.5) + (2 - 1) = 1.25
  EXPECT_EQ(sample(r, 0, 2, 1), 1.25);
}

TEST(Dsc1, SaturatesToTheAmplifiersRangeAndAddsItsOffset) {
  SampledRun r(made(blocks::control::dsc1_type()));
  r.at("y") = 0;
  ASSERT_EQ(r.block().start(r.values()), "");
  const double offset_units = -0.73 / (24.0 / 275);  // V_out0 in units of u: -8.3645833...
  EXPECT_NEAR(offset_units, -8.364583333333, 1e-12);
  EXPECT_EQ(sample(r, 0, 3, 0), 150);  // Kp e = 300
  EXPECT_EQ(r.at("v"), 300);
  EXPECT_EQ(r.at("drive"), 150 + offset_units);
  EXPECT_EQ(sample(r, 1.0 / 256, -2, 0), -125);  // -200
  EXPECT_EQ(r.at("v"), -200);
  EXPECT_EQ(sample(r, 2.0 / 256, 0.5, 0), 50);
  EXPECT_EQ(r.at("drive"), 50 + offset_units);
}

TEST(Dsc1, SamplesEvery256thOfASecondFromTheStart) {
  SampledRun r(made(blocks::control::dsc1_type()));
  r.at("y") = 0;
  ASSERT_EQ(r.start(0.5), "");
  r.advance_to(0.5 + 10.0 / 256);
  ASSERT_EQ(r.sample_times().size(), 11u);
  for (size_t i = 0; i < 11; ++i) EXPECT_EQ(r.sample_times()[i], 0.5 + static_cast<double>(i) / 256) << i;
}

// Kp = 0, Ki = 1, limits +-2, e = 1 five times, then -1.
std::vector<double> windup(double awu) {
  SampledRun r(made(blocks::control::pid_type()));
  r.at("Kp") = 0;
  r.at("Ki") = 1;
  r.at("umin") = -2;
  r.at("umax") = 2;
  r.at("awu") = awu;
  EXPECT_EQ(r.block().start(r.values()), "");
  std::vector<double> u;
  for (int i = 0; i < 5; ++i) u.push_back(sample(r, i, 1, 0));
  u.push_back(sample(r, 5, -1, 0));
  u.push_back(r.at("sum"));
  return u;
}

TEST(Pid, WindsUpByDefaultAsTheThesisControllerDoes) {
  // The sum reaches 5; the first negative error leaves it at 4, still saturated.
  EXPECT_EQ(windup(0), (std::vector<double>{1, 2, 2, 2, 2, 2, 4}));
}

TEST(Pid, ConditionalIntegrationStopsTheWindupWhenAsked) {
  // The sum stays 2 while saturated; the negative error brings u back at once.
  EXPECT_EQ(windup(1), (std::vector<double>{1, 2, 2, 2, 2, 1, 1}));
}

TEST(Pid, ACopyOfItsDiscreteVariablesGoesOnExactly) {
  SampledRun a = pid(), b = pid();
  ASSERT_EQ(a.block().start(a.values()), "");
  ASSERT_EQ(b.block().start(b.values()), "");
  const double w[] = {1, 1, 2, 2, -1, 0.5, 3};
  const double y[] = {0, 0.3, 0.9, 1.7, 1.1, 0.2, -0.4};
  for (int i = 0; i < 3; ++i) sample(a, i * 0.01, w[i], y[i]);
  for (const char* d : {"u", "drive", "v", "e", "sum", "yprev", "wprev"}) b.at(d) = a.at(d);
  for (int i = 3; i < 7; ++i) EXPECT_EQ(sample(a, i * 0.01, w[i], y[i]), sample(b, i * 0.01, w[i], y[i])) << i;
}

TEST(Pid, TheLimitsMustBeOrdered) {
  SampledRun r(made(blocks::control::pid_type()));
  r.at("umin") = 3;
  r.at("umax") = 3;
  EXPECT_EQ(r.block().start(r.values()), "umin must be < umax (3), not 3");
}

}  // namespace
}  // namespace clyde::test
