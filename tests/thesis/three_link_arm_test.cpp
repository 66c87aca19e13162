// The thesis three-link arm run from its repaired listings (scripts/thesis):
// tests that would catch a wrong model -- conservation of energy, the closed
// forms of the G = 0 and balanced cases, the compound pendulum of Fig 3.7,
// and M and Q against a numerical Newton-Euler evaluation.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>

#include "tests/interpreter/support/session_fixture.hpp"
#include "interpreter/run/model_ode.hpp"
#include "tests/support/three_link.hpp"

namespace clyde::test {
namespace {

class ThreeLinkArm : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  }
  void TearDown() override {
    unsetenv("CLYDE_PATH");
    SessionTest::TearDown();
  }

  // Largest |E(t) - E(0)| over the run, relative to the largest kinetic
  // energy reached (the energy the motion exchanges).
  double energy_drift(const ThreeLinkParams& p) {
    const interp::Results& r = results();
    const int c[6] = {r.column_of("theta1"), r.column_of("theta2"), r.column_of("theta3"),
                      r.column_of("thetadot1"), r.column_of("thetadot2"), r.column_of("thetadot3")};
    double e0 = 0, drift = 0, kinetic = 0;
    for (size_t i = 0; i < r.rows(); ++i) {
      const Vec3 q(r.at(i, c[0]), r.at(i, c[1]), r.at(i, c[2]));
      const Vec3 qd(r.at(i, c[3]), r.at(i, c[4]), r.at(i, c[5]));
      const double e = energy(p, q, qd);
      if (i == 0) e0 = e;
      drift = std::max(drift, std::fabs(e - e0));
      kinetic = std::max(kinetic, energy(p, q, qd) - energy(p, q, Vec3::Zero()));
    }
    return drift / kinetic;
  }
};

TEST_F(ThreeLinkArm, EnergyIsConservedWithoutTorques) {
  const ThreeLinkParams p = thesis_figures();
  for (const char* start : {"", "init theta2: -1.55", "init thetadot1: 0.1",
                            "init theta2: 0.7\ninit theta3: -2\ninit thetadot3: 1"}) {
    ASSERT_TRUE(run(std::string("thesis_arm 0.5\n") + start + "\nsimu 0 10 0.01")) << err();
    EXPECT_LT(energy_drift(p), 1e-7) << start;
  }
}

TEST_F(ThreeLinkArm, WithoutGravityTheWaistTurnsSteadily) {
  // Fig 3.9: G = 0, thetadot1(0) = 0.1: nothing else moves, theta1 = 0.1 t.
  ASSERT_TRUE(run("thesis_arm 0.5\npar G: 0\ninit thetadot1: 0.1\nsimu 0 10 0.01")) << err();
  const interp::Results& r = results();
  const int t1 = r.column_of("theta1"), t2 = r.column_of("theta2"), t3 = r.column_of("theta3");
  for (size_t i = 0; i < r.rows(); ++i) {
    EXPECT_NEAR(r.at(i, t1), 0.1 * r.time[i], 1e-9);
    EXPECT_NEAR(r.at(i, t2), 0, 1e-12);
    EXPECT_NEAR(r.at(i, t3), 0, 1e-12);
  }
}

TEST_F(ThreeLinkArm, BalancingTorquesLeaveOnlyTheWaistAccelerating) {
  // Fig 3.11: tau2 and tau3 hold the horizontal arm against gravity, so
  // theta2 = theta3 = 0 and the waist accelerates uniformly under tau1.
  ASSERT_TRUE(run("thesis_arm 0.5\npar torque1: 0.1\npar torque2: 5.88\npar torque3: 0.98\n"
                  "simu 0 10 0.01"))
      << err();
  const double m11 = listing_MQ(thesis_figures(), Vec3::Zero(), Vec3::Zero()).M(0, 0);
  const interp::Results& r = results();
  const int t1 = r.column_of("theta1"), t2 = r.column_of("theta2"), t3 = r.column_of("theta3");
  for (size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time[i];
    EXPECT_NEAR(r.at(i, t1), 0.5 * (0.1 / m11) * t * t, 1e-8 * (1 + t * t));
    EXPECT_NEAR(r.at(i, t2), 0, 1e-9);
    EXPECT_NEAR(r.at(i, t3), 0, 1e-9);
  }
}

// The period of theta2's oscillation about -pi/2, from its upward zero
// crossings in the stored results.
double shoulder_period(const interp::Results& r) {
  const int t2 = r.column_of("theta2");
  std::vector<double> upward;
  for (size_t i = 1; i < r.rows(); ++i) {
    const double a = r.at(i - 1, t2) + std::numbers::pi / 2, b = r.at(i, t2) + std::numbers::pi / 2;
    if (a < 0 && b >= 0) upward.push_back(r.time[i - 1] + (r.time[i] - r.time[i - 1]) * (-a) / (b - a));
  }
  EXPECT_GE(upward.size(), 5u);
  if (upward.size() < 2) return NAN;
  return (upward.back() - upward.front()) / static_cast<double>(upward.size() - 1);
}

// The slow mode of shoulder and elbow linearised about the hanging pose:
// M dq'' + K dq = 0 with K = dQ/dq by central differences of Newton-Euler.
double linearised_shoulder_period(const ThreeLinkParams& p) {
  const Vec3 q0(0, -std::numbers::pi / 2, 0);
  const Mat3 M = newton_euler_M(p, q0);
  Eigen::Matrix2d m2 = M.block<2, 2>(1, 1), k2;
  for (int j = 0; j < 2; ++j) {
    Vec3 dq = Vec3::Zero();
    dq(1 + j) = 1e-6;
    const Vec3 dQ = (newton_euler_Q(p, q0 + dq, Vec3::Zero()) - newton_euler_Q(p, q0 - dq, Vec3::Zero())) / 2e-6;
    k2.col(j) = dQ.segment<2>(1);
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(0.5 * (k2 + k2.transpose()), m2);
  return 2 * std::numbers::pi / std::sqrt(modes.eigenvalues()(0));
}

TEST_F(ThreeLinkArm, ALightElbowLeavesTheShoulderACompoundPendulum) {
  // Fig 3.7: theta2(0) = -1.55, a small swing about -pi/2. As m3 -> 0 the
  // shoulder is a uniform rod pivoted at its end: period 2 pi sqrt(2 l2 / 3g).
  const double rod = 2 * std::numbers::pi * std::sqrt(2 * 0.5 / (3 * 9.8));
  ASSERT_TRUE(run("thesis_arm 1e-5\ninit theta2: -1.55\nsimu 0 10 0.001")) << err();
  EXPECT_NEAR(shoulder_period(results()) / rod, 1, 1e-3);

  // With the figure's m3 = 1e-3 the period is 0.5% longer than the rod's,
  // not because the elbow is heavy but because its own pendulum frequency
  // (6.1 rad/s) is close to the shoulder's (5.4 rad/s): the two couple. The
  // linearised two-link model predicts the shift to 0.1%.
  ASSERT_TRUE(run("thesis_arm 1e-3\ninit theta2: -1.55\nsimu 0 10 0.001")) << err();
  ThreeLinkParams p = thesis_figures();
  p.m3 = 1e-3;
  p.I3y = p.I3z = p.m3 * p.l3 * p.l3 / 12;
  const double period = shoulder_period(results());
  EXPECT_NEAR(period / linearised_shoulder_period(p), 1, 1e-3);
  EXPECT_NEAR(period / rod, 1.005, 1e-3);
}

TEST_F(ThreeLinkArm, MAndQMatchNewtonEulerAtRandomStates) {
  ASSERT_TRUE(run("thesis_arm 0.5")) << err();
  const interp::Model& m = *session().model();
  interp::RunState st;
  interp::prepare_run(m, st, session().parameters(), session().initial_values(), 0);
  interp::ModelOde ode(m, st);
  auto slot = [&](const char* name, const char* sys) {
    return m.variables()[m.find_variable(name, m.find_system(sys))].slot;
  };
  const ThreeLinkParams p = thesis_figures();
  std::mt19937 rng(1989);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), rate(-3, 3);
  double worst_m = 0, worst_q = 0;
  for (int k = 0; k < 1000; ++k) {
    double y[6], ydot[6];
    for (int i = 0; i < 3; ++i) y[i] = angle(rng);
    for (int i = 3; i < 6; ++i) y[i] = rate(rng);
    ASSERT_EQ(ode.rhs(0, y, ydot), 0);
    const Vec3 q(y[0], y[1], y[2]), qd(y[3], y[4], y[5]);
    const Mat3 M = newton_euler_M(p, q);
    const Vec3 Q = newton_euler_Q(p, q, qd);
    const char* mnames[3][3] = {{"m11", "m12", "m13"}, {"m21", "m22", "m23"}, {"m31", "m32", "m33"}};
    const char* qnames[3] = {"q1", "q2", "q3"};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        worst_m = std::max(worst_m, std::fabs(st.slots[slot(mnames[i][j], "mqvalue")] - M(i, j)) / M.norm());
      worst_q = std::max(worst_q, std::fabs(st.slots[slot(qnames[i], "mqvalue")] - Q(i)) /
                                      std::max(1.0, Q.norm()));
    }
    // And the accelerations ThreeLinkSys computes are M^-1 (tau - Q).
    const Vec3 qdd = M.ldlt().solve(-Q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(ydot[3 + i], qdd(i), 1e-10 * (1 + qdd.norm()));
  }
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_q, 1e-12);
}

TEST_F(ThreeLinkArm, AMasslessElbowMakesMSingularAndTheRunSaysWhere) {
  // The thesis warns that m3 = 0 leaves M without an inverse.
  EXPECT_FALSE(run("thesis_arm 0\nsimu 0 10 0.01"));
  EXPECT_NE(err().find("simulation failed: at t = 0 (the start) the derivatives are not finite"),
            std::string::npos)
      << err();
  EXPECT_NE(err().find("MQValue.t:52:1: note: MM11[MQValue] = nan: (M22*M33-M23*M32)/DETM = nan for "
                       "M22*M33-M23*M32 = 0, DETM = 0 (with M22 = 0.08333333333, M33 = 0, "
                       "M23 = 0, M32 = 0, DETM = 0)"),
            std::string::npos)
      << err();
  EXPECT_EQ(session().results(), nullptr);  // refused at the start: no run kept
}

}  // namespace
}  // namespace clyde::test
