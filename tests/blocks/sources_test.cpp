// The signal sources: values at and between their edges, exactly; edges at
// exact instants (tstart not 0, a run not starting at 0); the solver is
// made to stop at every discontinuity (a sample) and at the ramp's kink.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "blocks/sources/pulse.hpp"
#include "blocks/sources/ramp.hpp"
#include "blocks/sources/sine.hpp"
#include "blocks/sources/square.hpp"
#include "blocks/sources/step.hpp"
#include "tests/blocks/support/sampled_run.hpp"

namespace clyde::test {
namespace {

using blocks::test::made;
using blocks::test::SampledRun;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Step, JumpsAtTstartAndHoldsEitherSide) {
  SampledRun r(made(blocks::sources::step_type()));
  r.at("amplitude") = 2.5;
  r.at("offset") = -1;
  r.at("tstart") = 1.25;
  ASSERT_EQ(r.start(0.3), "");
  EXPECT_EQ(r.at("y"), -1);
  EXPECT_EQ(r.next_sample(), 1.25);
  r.advance_to(1.2);
  EXPECT_EQ(r.at("y"), -1);
  r.advance_to(1.25);
  EXPECT_EQ(r.at("y"), 1.5);  // at the edge: the new value
  r.advance_to(100);
  EXPECT_EQ(r.at("y"), 1.5);
  EXPECT_EQ(r.sample_times(), (std::vector<double>{0.3, 1.25}));
  EXPECT_EQ(r.next_sample(), kInf);
}

TEST(Step, ARunStartingAtOrAfterTheStepStartsHigh) {
  for (double t0 : {1.25, 2.0}) {
    SampledRun r(made(blocks::sources::step_type()));
    r.at("tstart") = 1.25;
    ASSERT_EQ(r.start(t0), "");
    EXPECT_EQ(r.at("y"), 1) << t0;
    EXPECT_EQ(r.next_sample(), kInf) << t0;
  }
}

TEST(Ramp, RisesFromTstartAndStopsTheSolverAtTheKink) {
  SampledRun r(made(blocks::sources::ramp_type()));
  r.at("slope") = 4;
  r.at("offset") = 0.5;
  r.at("tstart") = 0.75;
  ASSERT_EQ(r.start(-1), "");
  EXPECT_EQ(r.next_sample(), 0.75);
  r.advance_to(-0.5);
  EXPECT_EQ(r.at("y"), 0.5);
  r.advance_to(0.75);
  EXPECT_EQ(r.at("y"), 0.5);
  r.advance_to(1);
  EXPECT_EQ(r.at("y"), 0.5 + 4 * 0.25);
  r.advance_to(3.5);
  EXPECT_EQ(r.at("y"), 0.5 + 4 * 2.75);
  EXPECT_EQ(r.sample_times(), (std::vector<double>{-1, 0.75}));
  EXPECT_EQ(r.next_sample(), kInf);
}

TEST(Sine, IsTheFormulaAndIsNotSampled) {
  SampledRun r(made(blocks::sources::sine_type()));
  EXPECT_FALSE(r.block().sampled());
  r.at("amplitude") = 3;
  r.at("freq") = 2;
  r.at("phase") = 0.5;
  r.at("offset") = 1;
  ASSERT_EQ(r.start(0), "");
  for (double t : {0.0, 0.1, 0.125, 1.7}) {
    r.advance_to(t);
    EXPECT_EQ(r.at("y"), 1 + 3 * std::sin(2 * std::numbers::pi * 2 * t + 0.5)) << t;
  }
  r.advance_to(0.125 - 0.5 / (4 * std::numbers::pi));  // the peak: 2 pi 2 t + 0.5 = pi/2
  EXPECT_NEAR(r.at("y"), 4, 1e-15);
}

// The square wave's edges are tstart + k period (up) and that + duty period
// (down), each computed as one expression: the sample instants are those
// doubles exactly, and the value at each is the new level.
TEST(Square, EdgesAtExactInstantsAndLevelsBetween) {
  SampledRun r(made(blocks::sources::square_type()));
  r.at("amplitude") = 2;
  r.at("offset") = 0.5;
  r.at("period") = 0.4;
  r.at("duty") = 0.25;
  r.at("tstart") = 0.7;
  ASSERT_EQ(r.start(0.1), "");
  EXPECT_EQ(r.at("y"), 0.5);  // before tstart: offset
  std::vector<double> want = {0.1};
  for (int k = 0; k < 50; ++k) {
    const double up = 0.7 + k * 0.4, down = up + 0.25 * 0.4;
    want.push_back(up);
    want.push_back(down);
    r.advance_to(up);
    EXPECT_EQ(r.at("y"), 2.5) << k;
    r.advance_to(up + 0.05);  // between the edges
    EXPECT_EQ(r.at("y"), 2.5) << k;
    r.advance_to(down);
    EXPECT_EQ(r.at("y"), -1.5) << k;
    r.advance_to(down + 0.2);
    EXPECT_EQ(r.at("y"), -1.5) << k;
  }
  EXPECT_EQ(r.sample_times(), want);
}

TEST(Square, ASampleAtAnyTimeGivesThatTimesLevel) {
  // A run that starts (or goes on) inside a period: the level there and the
  // next edge, not the first.
  SampledRun r(made(blocks::sources::square_type()));
  r.at("period") = 2;
  r.at("duty") = 0.5;
  r.at("tstart") = 1;
  ASSERT_EQ(r.start(6.5), "");  // period 2 (5..7): high until 6
  EXPECT_EQ(r.at("y"), -1);
  EXPECT_EQ(r.next_sample(), 7);
  ASSERT_EQ(r.start(5.5), "");
  EXPECT_EQ(r.at("y"), 1);
  EXPECT_EQ(r.next_sample(), 6);
}

TEST(Pulse, PulsesOfWidthEveryPeriod) {
  SampledRun r(made(blocks::sources::pulse_type()));
  r.at("amplitude") = 5;
  r.at("offset") = 1;
  r.at("period") = 0.1;
  r.at("width") = 0.03;
  r.at("tstart") = 0.25;
  ASSERT_EQ(r.start(0), "");
  EXPECT_EQ(r.at("y"), 1);
  std::vector<double> want = {0};
  for (int k = 0; k < 100; ++k) {
    const double up = 0.25 + k * 0.1, down = up + 0.03;
    want.push_back(up);
    want.push_back(down);
    r.advance_to(up);
    EXPECT_EQ(r.at("y"), 6) << k;
    r.advance_to(up + 0.02);
    EXPECT_EQ(r.at("y"), 6) << k;
    r.advance_to(down);
    EXPECT_EQ(r.at("y"), 1) << k;
    r.advance_to(down + 0.06);
    EXPECT_EQ(r.at("y"), 1) << k;
  }
  EXPECT_EQ(r.sample_times(), want);
}

TEST(Pulse, WidthMustBeShorterThanThePeriod) {
  SampledRun r(made(blocks::sources::pulse_type()));
  r.at("width") = 1;
  EXPECT_EQ(r.start(0), "width must be < period (1), not 1");
}

TEST(Sources, TakeNoArguments) {
  std::string error;
  EXPECT_FALSE(blocks::sources::square_type().make({"2"}, error));
  EXPECT_EQ(error, "square takes no arguments; set its parameters with par");
}

}  // namespace
}  // namespace clyde::test
