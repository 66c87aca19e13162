// The thesis three-link arm (section 3.3): the repaired appendix formulas
// (MQValue) against an independent Newton-Euler evaluation (eqs. 2-1..2-12),
// energy conservation, and an external reference trajectory (Fig 3.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/draws.hpp"
#include "tests/support/three_link.hpp"

namespace clyde::test {
namespace {

constexpr double kPi = std::numbers::pi;

struct NamedParams {
  const char* name;
  ThreeLinkParams params;
};

// Both thesis sets have I1y = I2x = I3x = 0, which would hide any error in
// the terms carrying those inertias; a third set with every inertia nonzero
// and distinct exercises them.
ThreeLinkParams generic_params() {
  ThreeLinkParams p{};
  p.l1 = 0.35, p.l2 = 0.55, p.l3 = 0.45;
  p.m1 = 3, p.m2 = 2, p.m3 = 1.5;
  p.G = 9.81;
  p.I1x = 0.07, p.I1y = 0.05, p.I1z = 0.03;
  p.I2x = 0.011, p.I2y = 0.052, p.I2z = 0.047;
  p.I3x = 0.008, p.I3y = 0.031, p.I3z = 0.027;
  return p;
}

std::vector<NamedParams> parameter_sets() {
  return {{"thesis_listing", thesis_listing()},
          {"thesis_figures", thesis_figures()},
          {"generic", generic_params()}};
}

struct State {
  Vec3 q, qd;
};

// Fixed seed: the same 1000 states on every run.
std::vector<State> random_states(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3.0, 3.0);
  std::vector<State> states(count);
  for (State& s : states) {
    s.q = draws<3>(angle, rng);
    s.qd = draws<3>(rate, rng);
  }
  return states;
}

TEST(ThreeLink, ListingFormulasEqualNewtonEuler) {
  for (const auto& [name, p] : parameter_sets()) {
    double worst_m = 0, worst_q = 0;
    for (const State& s : random_states(1000, 20240601)) {
      const ListingMQ listing = listing_MQ(p, s.q, s.qd);
      const Mat3 m = newton_euler_M(p, s.q);
      const Vec3 q = newton_euler_Q(p, s.q, s.qd);
      const double dm = (listing.M - m).norm() / m.norm();
      const double dq = (listing.Q - q).norm() / q.norm();
      worst_m = std::max(worst_m, dm);
      worst_q = std::max(worst_q, dq);
      ASSERT_LE(dm, 1e-12) << name << " M at q = " << s.q.transpose();
      ASSERT_LE(dq, 1e-12) << name << " Q at q = " << s.q.transpose()
                           << ", qd = " << s.qd.transpose();
    }
    std::cout << name << ": max |M_listing - M_NE| / |M_NE| = " << worst_m
              << ", max |Q_listing - Q_NE| / |Q_NE| = " << worst_q << "\n";
  }
}

TEST(ThreeLink, MassMatrixSymmetricPositiveDefiniteAndInverted) {
  for (const auto& [name, p] : parameter_sets()) {
    double worst_sym = 0, worst_inv = 0, smallest_eig = 1e300;
    for (const State& s : random_states(1000, 7)) {
      const Mat3 m = newton_euler_M(p, s.q);
      const double sym = (m - m.transpose()).norm() / m.norm();
      worst_sym = std::max(worst_sym, sym);
      ASSERT_LE(sym, 1e-12) << name;
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (m + m.transpose()));
      smallest_eig = std::min(smallest_eig, eig.eigenvalues()[0] / m.norm());
      ASSERT_GT(eig.eigenvalues()[0], 0.0) << name << " at q = " << s.q.transpose();
      ASSERT_EQ(Eigen::LLT<Mat3>(m).info(), Eigen::Success) << name;

      const ListingMQ listing = listing_MQ(p, s.q, s.qd);
      const double inv = (listing.M * listing.Minv - Mat3::Identity()).norm();
      worst_inv = std::max(worst_inv, inv);
      ASSERT_LE(inv, 1e-12) << name << " at q = " << s.q.transpose();
    }
    std::cout << name << ": max asymmetry " << worst_sym << ", max |M Minv - I| "
              << worst_inv << ", smallest eigenvalue / |M| " << smallest_eig << "\n";
  }
}

// eq. 2-14 holds for the recursion itself (tau is affine in qdd), and the
// energy's kinetic part is qd' M qd / 2: two more views of the same model.
TEST(ThreeLink, NewtonEulerIsConsistentWithEnergy) {
  for (const auto& [name, p] : parameter_sets()) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> acc(-5.0, 5.0);
    for (const State& s : random_states(200, 11)) {
      const Vec3 qdd = draws<3>(acc, rng);
      const Mat3 m = newton_euler_M(p, s.q);
      const Vec3 tau = newton_euler_torque(p, s.q, s.qd, qdd);
      const Vec3 expected = m * qdd + newton_euler_Q(p, s.q, s.qd);
      EXPECT_LE((tau - expected).norm(), 1e-12 * expected.norm()) << name;

      const double kinetic = energy(p, s.q, s.qd) - energy(p, s.q, Vec3::Zero());
      const double from_m = 0.5 * s.qd.dot(m * s.qd);
      EXPECT_NEAR(kinetic, from_m, 1e-12 * from_m) << name;
    }
  }
}

TEST(ThreeLink, HandCodedRhsEqualsListing) {
  for (const auto& [name, p] : parameter_sets()) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> tq(-10.0, 10.0);
    for (const State& s : random_states(1000, 3)) {
      const double torque[3] = {tq(rng), tq(rng), tq(rng)};
      const double y[6] = {s.q[0], s.q[1], s.q[2], s.qd[0], s.qd[1], s.qd[2]};
      double ydot[6];
      hand_coded_rhs(p, torque, y, ydot);
      const ListingMQ listing = listing_MQ(p, s.q, s.qd);
      const Vec3 acc = listing.Minv * (Vec3(torque[0], torque[1], torque[2]) - listing.Q);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(ydot[i], y[3 + i]);
      const Vec3 got(ydot[3], ydot[4], ydot[5]);
      // Within M's condition number of rounding: the two solve differently
      // (the listing's inverse, the hand code's determinant), so where M is
      // nearly singular they differ by its condition times the rounding,
      // which each compiler does its own way (the sanitised build is Clang).
      const double condition =
          listing.M.cwiseAbs().rowwise().sum().maxCoeff() *
          listing.Minv.cwiseAbs().rowwise().sum().maxCoeff();
      EXPECT_LE((got - acc).norm(), 1e-15 * condition * acc.norm())
          << name << ", condition " << condition;
    }
  }
}

// Section 3.3.1 b): the formulas REDUCE printed for the listing's numbers,
// with `80000g` read as 8000g. Their integers are exact for the listing's
// rounded inertias (0.104, 0.133), not for the m l^2/12 that b) states.
TEST(ThreeLink, NumericFormulasOfSection331b) {
  const ThreeLinkParams p = thesis_listing();
  const double g = p.G;
  double worst = 0;
  for (const State& s : random_states(200, 17)) {
    const double t2 = s.q[1], t3 = s.q[2];
    const double d1 = s.qd[0], d2 = s.qd[1], d3 = s.qd[2];
    Mat3 m = Mat3::Zero();
    m(0, 0) = (4000 * std::cos(2 * t2 + t3) + 1066 * std::cos(2 * (t2 + t3)) +
               5833 * std::cos(2 * t2) + 4000 * std::cos(t3) + 6899) / 4000;
    m(1, 1) = (4000 * std::cos(t3) + 6899) / 2000;
    m(1, 2) = m(2, 1) = (1000 * std::cos(t3) + 533) / 1000;
    m(2, 2) = 533.0 / 1000;
    Vec3 q;
    q[0] = -((4000 * d2 + 2000 * d3) * d1 * std::sin(2 * t2 + t3) +
             1066 * (d2 + d3) * d1 * std::sin(2 * (t2 + t3)) +
             5833 * d1 * d2 * std::sin(2 * t2) + 2000 * d1 * d3 * std::sin(t3)) / 2000;
    q[1] = ((4000 * std::sin(2 * t2 + t3) + 1066 * std::sin(2 * (t2 + t3)) +
             5833 * std::sin(2 * t2)) * d1 * d1 -
            8000 * d2 * d3 * std::sin(t3) - 4000 * d3 * d3 * std::sin(t3) +
            8000 * g * std::cos(t2 + t3) + 25000 * g * std::cos(t2)) / 4000;
    q[2] = ((1000 * std::sin(2 * t2 + t3) + 533 * std::sin(2 * (t2 + t3)) +
             1000 * std::sin(t3)) * d1 * d1 +
            2000 * d2 * d2 * std::sin(t3) + 4000 * g * std::cos(t2 + t3)) / 2000;
    const Mat3 m_ne = newton_euler_M(p, s.q);
    const Vec3 q_ne = newton_euler_Q(p, s.q, s.qd);
    EXPECT_LE((m - m_ne).norm(), 1e-12 * m_ne.norm());
    EXPECT_LE((q - q_ne).norm(), 1e-12 * q_ne.norm());
    worst = std::max({worst, (m - m_ne).norm() / m_ne.norm(), (q - q_ne).norm() / q_ne.norm()});
  }
  std::cout << "section 3.3.1 b) vs Newton-Euler: max relative difference " << worst << "\n";
}

// The typos of section 3.3.1 a) are real: each printed variant departs from
// Newton-Euler by more than 1e-3 of the entry, where the repaired form holds
// to 1e-12 (figure parameters, where I2x = 0 but I2z > 0).
TEST(ThreeLink, PrintedTyposOfSection331aAreErrors) {
  const ThreeLinkParams p = thesis_figures();
  const Vec3 q(0.3, 0.7, -0.4), qd(0.9, -1.1, 0.6);
  const ListingMQ listing = listing_MQ(p, q, qd);
  const Mat3 m = newton_euler_M(p, q);
  const Vec3 Q = newton_euler_Q(p, q, qd);

  // M(2,2) printed with 4 I2x: off by I2z.
  const double m22_printed = listing.M(1, 1) - p.I2z + p.I2x;
  EXPECT_GT(std::abs(m22_printed - m(1, 1)), 1e-3 * std::abs(m(1, 1)));

  // Q(1,1) printed with cos 2(theta2 + theta3) in the first term.
  const double a3 = p.m3 * p.l3 * p.l3 - 4 * p.I3x + 4 * p.I3y;
  const double s = std::sin(2 * (q[1] + q[2])), c = std::cos(2 * (q[1] + q[2]));
  const double q1_printed = listing.Q[0] + a3 * (qd[1] + qd[2]) * qd[0] * (s - c) / 4;
  EXPECT_GT(std::abs(q1_printed - Q[0]), 1e-3 * std::abs(Q[0]));

  // Q(2,1) printed without the theta1dot^2 sin 2 theta2 term.
  const double b2 = (p.m2 + 4 * p.m3) * p.l2 * p.l2 - 4 * p.I2x + 4 * p.I2y;
  const double q2_printed = listing.Q[1] - b2 * qd[0] * qd[0] * std::sin(2 * q[1]) / 8;
  EXPECT_GT(std::abs(q2_printed - Q[1]), 1e-3 * std::abs(Q[1]));
}

using State6 = std::array<double, 6>;

State6 rk4_step(const ThreeLinkParams& p, const double torque[3], const State6& y,
                double h) {
  State6 k1, k2, k3, k4, tmp;
  hand_coded_rhs(p, torque, y.data(), k1.data());
  for (int i = 0; i < 6; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
  hand_coded_rhs(p, torque, tmp.data(), k2.data());
  for (int i = 0; i < 6; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
  hand_coded_rhs(p, torque, tmp.data(), k3.data());
  for (int i = 0; i < 6; ++i) tmp[i] = y[i] + h * k3[i];
  hand_coded_rhs(p, torque, tmp.data(), k4.data());
  State6 next;
  for (int i = 0; i < 6; ++i)
    next[i] = y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return next;
}

double state_energy(const ThreeLinkParams& p, const State6& y) {
  return energy(p, Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]));
}

// The row of a reference CSV (t, theta1..3, thetadot1..3) at time t.
std::vector<double> reference_row(const std::string& path, double t) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    if (row.size() == 7 && std::abs(row[0] - t) < 1e-9) return row;
  }
  ADD_FAILURE() << "no row at t = " << t << " in " << path;
  return {};
}

// Fig 3.5: zero torque, at rest, horizontal; RK4 with h = 1e-4 for 2 s.
TEST(ThreeLink, Fig3_5EnergyConservedAndMatchesReference) {
  const ThreeLinkParams p = thesis_figures();
  const double torque[3] = {0, 0, 0};
  const double h = 1e-4;
  State6 y{};
  const double e0 = state_energy(p, y);
  double worst = 0, largest_kinetic = 0;
  State6 at_one{};
  for (int step = 1; step <= 20000; ++step) {
    y = rk4_step(p, torque, y, h);
    const double e = state_energy(p, y);
    worst = std::max(worst, std::abs(e - e0));
    largest_kinetic = std::max(
        largest_kinetic, e - energy(p, Vec3(y[0], y[1], y[2]), Vec3::Zero()));
    if (step == 10000) at_one = y;
  }
  // Relative to the energy exchanged (the largest kinetic energy reached),
  // which the potential datum cannot inflate.
  const double relative = worst / largest_kinetic;
  std::cout << "Fig 3.5 RK4: max |E - E0| = " << worst << " J, relative to max kinetic "
            << largest_kinetic << " J: " << relative << "\n";
  EXPECT_LE(relative, 1e-9);

  const std::vector<double> ref = reference_row(
      CLYDE_SOURCE_DIR "/tests/data/reference/ch3/ch3_fig3_5.csv", 1.0);
  ASSERT_EQ(ref.size(), 7u);
  double worst_ref = 0;
  for (int i = 0; i < 6; ++i) {
    worst_ref = std::max(worst_ref, std::abs(at_one[i] - ref[1 + i]));
    EXPECT_NEAR(at_one[i], ref[1 + i], 1e-6) << "component " << i;
  }
  std::cout << "Fig 3.5 RK4 vs reference at t = 1 s: max difference " << worst_ref << "\n";
}

// The other cases of section 3.3.3 (the README of tests/data/reference), at
// t = 1 s: they exercise the waist coupling, the torques and G = 0.
TEST(ThreeLink, OtherFiguresMatchReferenceAtOneSecond) {
  struct Case {
    const char* file;
    double G, m3, theta2, thetadot1;
    double torque[3];
  };
  const Case cases[] = {
      {"ch3_fig3_6", 9.8, 0.5, -1.55, 0, {0, 0, 0}},
      {"ch3_fig3_7", 9.8, 1e-3, -1.55, 0, {0, 0, 0}},
      {"ch3_fig3_8", 9.8, 0.5, 0, 0.1, {0, 0, 0}},
      {"ch3_fig3_9", 0, 0.5, 0, 0.1, {0, 0, 0}},
      {"ch3_fig3_10", 0, 0.5, -1, 0, {0.1, 0, 0}},
      {"ch3_fig3_11", 9.8, 0.5, 0, 0, {0.1, 5.88, 0.98}},
      {"ch3_fig3_11_refG0", 0, 0.5, 0, 0, {0.1, 0, 0}},
      {"ch3_fig3_12", 9.8, 0.5, 0, 0, {0.1, 5.88, 1}},
      {"ch3_fig3_13", 9.8, 0.5, 0, 0, {0.1, 2, 0.1}},
  };
  for (const Case& c : cases) {
    ThreeLinkParams p = thesis_figures();
    p.G = c.G;
    p.m3 = c.m3;  // a thin rod still: its inertias scale with its mass
    p.I3y = p.I3z = p.m3 * p.l3 * p.l3 / 12;
    State6 y{};
    y[1] = c.theta2;
    y[3] = c.thetadot1;
    for (int step = 0; step < 10000; ++step) y = rk4_step(p, c.torque, y, 1e-4);
    const std::vector<double> ref = reference_row(
        std::string(CLYDE_SOURCE_DIR "/tests/data/reference/ch3/") + c.file + ".csv", 1.0);
    ASSERT_EQ(ref.size(), 7u) << c.file;
    double worst = 0;
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(y[i] - ref[1 + i]));
    std::cout << c.file << " RK4 vs reference at t = 1 s: max difference " << worst << "\n";
    EXPECT_LE(worst, 1e-6) << c.file;
  }
}

}  // namespace
}  // namespace clyde::test
