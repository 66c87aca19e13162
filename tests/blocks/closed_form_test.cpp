// The library against closed forms: the 2-link planar arm with point masses
// of eqs. 2-22/2-23 (Craig), and the thesis three-link arm of section 3.3
// against tests/support's Newton-Euler and repaired-listing oracles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/thesis.hpp"
#include "tests/support/draws.hpp"
#include "tests/support/three_link.hpp"

namespace clyde::blocks::arm {
namespace {

constexpr double kPi = std::numbers::pi;

double rel(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).norm() / std::max(want.norm(), 1e-300);
}

// Fig. 2.2: both masses at the links' distal ends, i.e. at the DH frame
// origins; planar (alpha = 0, d = 0); gravity along -y of the plane, as the
// g C1, g C12 terms of eq. 2-22 say.
Chain two_link(double m1, double m2, double l1, double l2, double g) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -g, 0);
  Link a;
  a.a = l1;
  a.mass = m1;
  Link b;
  b.a = l2;
  b.mass = m2;
  chain.links = {a, b};
  return chain;
}

struct TwoLinkMQ {
  Eigen::Matrix2d m;
  Eigen::Vector2d q;
};

// eqs. 2-22, 2-23 as M and Q.
TwoLinkMQ craig(double m1, double m2, double l1, double l2, double g, const Eigen::Vector2d& th,
                const Eigen::Vector2d& thd) {
  const double c1 = std::cos(th[0]), c2 = std::cos(th[1]), s2 = std::sin(th[1]);
  const double c12 = std::cos(th[0] + th[1]);
  TwoLinkMQ out;
  out.m << l2 * l2 * m2 + 2 * l1 * l2 * m2 * c2 + l1 * l1 * (m1 + m2), l2 * l2 * m2 + l1 * l2 * m2 * c2,
      l2 * l2 * m2 + l1 * l2 * m2 * c2, l2 * l2 * m2;
  out.q << -m2 * l1 * l2 * s2 * thd[1] * thd[1] - 2 * m2 * l1 * l2 * s2 * thd[0] * thd[1] +
               m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1,
      m2 * l1 * l2 * s2 * thd[0] * thd[0] + m2 * l2 * g * c12;
  return out;
}

TEST(ClosedForm, TwoLinkPointMassesEqualEqs2_22And2_23) {
  const double m1 = 2.5, m2 = 1.5, l1 = 0.7, l2 = 0.45, g = 9.81;
  std::mt19937_64 rng(2022);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3, 3);
  // The same arm twice: m2 on link 2, and link 2 massless carrying m2 as the
  // end mass at its tip.
  const Chain on_link = two_link(m1, m2, l1, l2, g);
  Chain as_end_mass = two_link(m1, 0, l1, l2, g);
  as_end_mass.end_mass = m2;
  for (const Chain* chain : {&on_link, static_cast<const Chain*>(&as_end_mass)}) {
    Workspace ws(*chain);
    Eigen::MatrixXd m(2, 2);
    Eigen::VectorXd q_bias(2), qdd(2), tau(2);
    double worst_m = 0, worst_q = 0, worst_fd = 0;
    for (int k = 0; k < 1000; ++k) {
      const Eigen::Vector2d th = clyde::test::draws<2>(angle, rng);
      const Eigen::Vector2d thd = clyde::test::draws<2>(rate, rng);
      const TwoLinkMQ want = craig(m1, m2, l1, l2, g, th, thd);
      mass_matrix(*chain, ws, th, m);
      bias(*chain, ws, th, thd, q_bias);
      worst_m = std::max(worst_m, rel(m, want.m));
      worst_q = std::max(worst_q, rel(q_bias, want.q));
      ASSERT_LE(rel(m, want.m), 1e-12) << "th = " << th.transpose();
      ASSERT_LE(rel(q_bias, want.q), 1e-12) << "th = " << th.transpose()
                                            << ", thd = " << thd.transpose();
      // And the forward dynamics solve eq. 2-14 for the accelerations.
      tau = clyde::test::draws<2>(rate, rng);
      forward_dynamics(*chain, ws, th, thd, tau, qdd);
      const Eigen::Vector2d want_qdd = want.m.ldlt().solve(tau - want.q);
      worst_fd = std::max(worst_fd, rel(qdd, want_qdd));
    }
    EXPECT_LE(worst_fd, 1e-9);
    std::cout << (chain == &on_link ? "m2 on link 2" : "m2 as end mass")
              << ": max rel. error M " << worst_m << ", Q " << worst_q << ", ABA qdd "
              << worst_fd << "\n";
  }
}

Chain thesis_chain(const clyde::test::ThreeLinkParams& p) {
  return thesis_three_link(p.m1, p.m2, p.m3, p.l1, p.l2, p.l3, p.G, p.I1x, p.I1y, p.I1z, p.I2x,
                           p.I2y, p.I2z, p.I3x, p.I3y, p.I3z);
}

// Every inertia nonzero and distinct, so that no term can hide behind a zero.
clyde::test::ThreeLinkParams generic_params() {
  clyde::test::ThreeLinkParams p{};
  p.l1 = 0.35, p.l2 = 0.55, p.l3 = 0.45;
  p.m1 = 3, p.m2 = 2, p.m3 = 1.5;
  p.G = 9.81;
  p.I1x = 0.07, p.I1y = 0.05, p.I1z = 0.03;
  p.I2x = 0.011, p.I2y = 0.052, p.I2z = 0.047;
  p.I3x = 0.008, p.I3y = 0.031, p.I3z = 0.027;
  return p;
}

TEST(ClosedForm, ThesisThreeLinkEqualsNewtonEulerAndListing) {
  const std::pair<const char*, clyde::test::ThreeLinkParams> sets[] = {
      {"thesis_figures", clyde::test::thesis_figures()},
      {"thesis_listing", clyde::test::thesis_listing()},
      {"generic", generic_params()}};
  for (const auto& [name, p] : sets) {
    const Chain chain = thesis_chain(p);
    ASSERT_EQ(check(chain), "") << name;
    Workspace ws(chain);
    Eigen::MatrixXd m(3, 3);
    Eigen::VectorXd q_bias(3);
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3, 3);
    double worst_ne = 0, worst_listing = 0;
    for (int k = 0; k < 1000; ++k) {
      const Eigen::Vector3d q = clyde::test::draws<3>(angle, rng);
      const Eigen::Vector3d qd = clyde::test::draws<3>(rate, rng);
      mass_matrix(chain, ws, q, m);
      bias(chain, ws, q, qd, q_bias);
      const Eigen::Matrix3d m_ne = clyde::test::newton_euler_M(p, q);
      const Eigen::Vector3d q_ne = clyde::test::newton_euler_Q(p, q, qd);
      const clyde::test::ListingMQ listing = clyde::test::listing_MQ(p, q, qd);
      const double e_ne = std::max(rel(m, m_ne), rel(q_bias, q_ne));
      const double e_listing = std::max(rel(m, listing.M), rel(q_bias, listing.Q));
      worst_ne = std::max(worst_ne, e_ne);
      worst_listing = std::max(worst_listing, e_listing);
      ASSERT_LE(e_ne, 1e-12) << name << " q = " << q.transpose() << " qd = " << qd.transpose();
      ASSERT_LE(e_listing, 1e-12) << name << " q = " << q.transpose();
    }
    std::cout << name << ": max rel. error vs Newton-Euler oracle " << worst_ne
              << ", vs repaired listing " << worst_listing << "\n";
  }
}

// The thesis's energy (potential zero at the base) is the library's.
TEST(ClosedForm, ThesisThreeLinkEnergyEqualsOracle) {
  const clyde::test::ThreeLinkParams p = generic_params();
  const Chain chain = thesis_chain(p);
  Workspace ws(chain);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3, 3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d q = clyde::test::draws<3>(angle, rng);
    const Eigen::Vector3d qd = clyde::test::draws<3>(rate, rng);
    const double want = clyde::test::energy(p, q, qd);
    EXPECT_NEAR(energy(chain, ws, q, qd), want, 1e-12 * std::abs(want) + 1e-14);
  }
}

}  // namespace
}  // namespace clyde::blocks::arm
