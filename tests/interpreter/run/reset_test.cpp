// WHEN resets against closed forms: a bouncing ball's bounce times, apex
// heights and energies (a geometric series), simultaneous resets, one-shot
// conditions, the rows stored at a reset, every method, and the Zeno point.
#include <cmath>

#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kBall = R"(CONTINUOUS SYSTEM ball
STATE h v
DER dh dv
dh = v
dv = -g
energy = g*h + v^2/2
WHEN h < 0 AND v < 0 THEN v = -e*v
g: 9.81
e: 0.8
h: 1
END
)";

constexpr double kG = 9.81, kE = 0.8, kH0 = 1.0;

// The ball falls from kH0 and loses a factor kE of its speed at each bounce:
// bounce k (k = 1, 2, ...) at t_1 + sum_{j=1}^{k-1} 2 e^j v0 / g, leaving
// with e^k v0, so its next apex is e^(2k) h0 high, e^k v0 / g later.
const double kV0 = std::sqrt(2 * kG * kH0);
double bounce_time(int k) {
  double t = std::sqrt(2 * kH0 / kG);
  for (int j = 1; j < k; ++j) t += 2 * std::pow(kE, j) * kV0 / kG;
  return t;
}
double apex_time(int k) { return bounce_time(k) + std::pow(kE, k) * kV0 / kG; }
double apex_height(int k) { return std::pow(kE, 2 * k) * kH0; }

class Reset : public SessionTest {
 protected:
  std::vector<double> reset_times() {
    std::vector<double> out;
    for (const interp::EventRecord& e : results().events)
      if (e.what.find(" reset ") != std::string::npos) out.push_back(e.time);
    return out;
  }
};

TEST_F(Reset, BounceTimesFollowTheGeometricSeries) {
  write("ball.t", kBall);
  // CVODE at tight tolerances to 1e-9, the default method and tolerances
  // to 1e-6 (relative).
  const struct {
    const char* setup;
    double tolerance;
  } cases[] = {{"algor bdf\nerror 1e-12", 1e-9},
               {"algor adams\nerror 1e-12", 1e-9},
               {"algor dopri45", 1e-6}};
  for (const auto& c : cases) {
    ASSERT_TRUE(run(std::string("syst ball\n") + c.setup + "\nsimu 0 3.5 0.5")) << err();
    const std::vector<double> t = reset_times();
    ASSERT_EQ(t.size(), 9u) << c.setup;  // bounce 10 is at 3.58
    for (int k = 1; k <= 9; ++k)
      EXPECT_NEAR(t[k - 1], bounce_time(k), c.tolerance * bounce_time(k)) << c.setup << " k=" << k;
  }
}

TEST_F(Reset, ApexHeightsShrinkByTheSquareOfTheRestitution) {
  write("ball.t", kBall);
  for (int k = 1; k <= 4; ++k) {
    ASSERT_TRUE(run("syst ball\nalgor bdf\nerror 1e-12\nsimu 0 " +
                    interp::format_number(apex_time(k), 17) + " 0.5"))
        << err();
    EXPECT_NEAR(final_value("h"), apex_height(k), 1e-9 * apex_height(k)) << k;
    EXPECT_NEAR(final_value("v"), 0, 1e-9 * kV0) << k;
  }
}

TEST_F(Reset, EachBounceLeavesTheSquareOfTheRestitutionOfTheEnergy) {
  write("ball.t", kBall);
  ASSERT_TRUE(run("syst ball\nstore h v energy\nalgor bdf\nerror 1e-12\nsimu 0 3.5 0.05")) << err();
  const interp::Results& r = results();
  const int energy = r.column_of("energy"), v = r.column_of("v");
  ASSERT_GE(energy, 0);
  // Every reset stores the point before and the point after, at one time.
  int bounces = 0;
  double expected = kG * kH0;
  for (size_t i = 0; i < r.rows(); ++i) {
    if (i > 0 && r.time[i] == r.time[i - 1]) {
      ++bounces;
      EXPECT_LT(r.at(i - 1, v), 0);
      EXPECT_NEAR(r.at(i, v), -kE * r.at(i - 1, v), 1e-12);
      EXPECT_NEAR(r.at(i, energy) / r.at(i - 1, energy), kE * kE, 1e-9) << "bounce " << bounces;
      expected *= kE * kE;
    }
    // Between bounces the energy stays what the last bounce left.
    EXPECT_NEAR(r.at(i, energy), expected, 1e-9 * kG * kH0) << "t = " << r.time[i];
  }
  EXPECT_EQ(bounces, 9);
}

TEST_F(Reset, EveryMethodBounces) {
  write("ball.t", kBall);
  // The fixed-step methods locate the floor on their interpolant: exact for
  // the parabola with rk4, first order with euler.
  const struct {
    const char* method;
    double tolerance;
  } cases[] = {{"dopri45", 1e-6}, {"rkf45", 1e-6}, {"adams", 1e-5}, {"bdf", 1e-5},
               {"rk4 0.01", 1e-9}, {"euler 0.001", 2e-2}};
  for (const auto& c : cases) {
    ASSERT_TRUE(run(std::string("syst ball\nalgor ") + c.method + "\nsimu 0 2 0.5")) << err();
    const std::vector<double> t = reset_times();
    ASSERT_EQ(t.size(), 3u) << c.method;
    for (int k = 1; k <= 3; ++k)
      EXPECT_NEAR(t[k - 1], bounce_time(k), c.tolerance * bounce_time(k)) << c.method;
  }
}

TEST_F(Reset, AZenoPointStopsTheRunAndKeepsTheResults) {
  write("ball.t", kBall);
  EXPECT_FALSE(run("syst ball\nsimu 0 10 0.01"));
  const interp::Results& r = results();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_NE(r.failure->message.find("WHEN h < 0 AND v < 0 (ball.t:7) would fire again"),
            std::string::npos)
      << r.failure->message;
  // The bounces accumulate at t_1 (1 + 2e/(1-e)).
  const double zeno = std::sqrt(2 * kH0 / kG) * (1 + 2 * kE / (1 - kE));
  EXPECT_NEAR(r.t_reached, zeno, 1e-6);
  EXPECT_NEAR(r.time.back(), r.t_reached, 1e-12);
  EXPECT_GT(r.rows(), 400u);  // the points up to there are kept
  EXPECT_NE(err().find("the results up to there are kept"), std::string::npos) << err();
}

TEST_F(Reset, ContinuingGoesOnBouncing) {
  write("ball.t", kBall);
  ASSERT_TRUE(run("syst ball\nerror 1e-10\nsimu 0 2 0.5")) << err();
  const double h = final_value("h"), v = final_value("v");
  // Stopped at 1 s, between bounces 1 and 2, on its way down again.
  ASSERT_TRUE(run("simu 0 1 0.5\nsimu cont 2")) << err();
  EXPECT_EQ(reset_times().size(), 2u);  // bounces 2 and 3
  EXPECT_NEAR(final_value("h"), h, 1e-8);
  EXPECT_NEAR(final_value("v"), v, 1e-8);
}

TEST_F(Reset, AllNewValuesComeFromTheValuesBeforeTheEvent) {
  write("swap.t", R"(CONTINUOUS SYSTEM swap
STATE x y
DER dx dy
dx = 1
dy = 0
WHEN x > 1 THEN x = y, y = x
y: 5
END
)");
  ASSERT_TRUE(run("syst swap\nerror 1e-10\nsimu 0 2 0.5")) << err();
  EXPECT_EQ(reset_times().size(), 1u);  // x stays above 1 after the swap
  EXPECT_NEAR(final_value("x"), 5 + 1, 1e-8);
  EXPECT_NEAR(final_value("y"), 1, 1e-8);
}

TEST_F(Reset, AConditionTrueAtTheStartOrAfterItsResetFiresOnce) {
  write("once.t", R"(CONTINUOUS SYSTEM once
STATE x z
DER dx dz
TIME t
dx = 1
dz = 1
WHEN t > 1 THEN x = 0
WHEN t > -1 THEN z = 0
END
)");
  ASSERT_TRUE(run("syst once\nerror 1e-10\nsimu 0 3 0.5")) << err();
  ASSERT_EQ(reset_times().size(), 1u);
  EXPECT_NEAR(reset_times()[0], 1, 1e-9);
  EXPECT_NEAR(final_value("x"), 2, 1e-8);
  EXPECT_NEAR(final_value("z"), 3, 1e-8);  // t > -1 held from the start
}

TEST_F(Reset, AResetMayUseComputedVariablesAndResetsCascade) {
  // The first WHEN empties x into a counter through an auxiliary; the reset
  // of c makes the second WHEN's condition true at the same instant.
  write("cascade.t", R"(CONTINUOUS SYSTEM cascade
STATE x c n
DER dx dc dn
dx = 1
dc = 0
dn = 0
twice = 2*x
WHEN x >= 1 THEN x = 0, c = c + twice
WHEN c > 3 THEN c = 0, n = n + 1
END
)");
  ASSERT_TRUE(run("syst cascade\nerror 1e-10\nsimu 0 2.5 0.5")) << err();
  // x reaches 1 at t = 1 (c = 2) and t = 2 (c = 4 > 3: c = 0, n = 1).
  EXPECT_NEAR(final_value("c"), 0, 1e-8);
  EXPECT_NEAR(final_value("n"), 1, 1e-12);
  EXPECT_NEAR(final_value("x"), 0.5, 1e-8);
  EXPECT_EQ(reset_times().size(), 3u);
}

TEST_F(Reset, ANonFiniteNewValueStopsTheRun) {
  write("bad.t", R"(CONTINUOUS SYSTEM bad
STATE x
DER dx
dx = 1
WHEN x > 1 THEN x = 1/(x - x)
END
)");
  EXPECT_FALSE(run("syst bad\nsimu 0 2 0.5"));
  ASSERT_TRUE(results().failure.has_value());
  EXPECT_NE(results().failure->message.find("WHEN x > 1 (bad.t:5) gave x the value inf"),
            std::string::npos)
      << results().failure->message;
  EXPECT_NEAR(results().t_reached, 1, 1e-9);
}

}  // namespace
}  // namespace clyde::test
