// The articulated-body algorithm on a prepared workspace (what the arm
// block runs in every right-hand side): the same numbers as
// forward_dynamics, and on chains whose twists are all multiples of pi/2
// (planar and axis-aligned joints, where the joint-frame steps skip their
// multiplications by exact zeros) the same dynamics as CRBA and RNEA.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "blocks/arm/dynamics.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace clyde::blocks::arm {
namespace {

using test::random_chain;
using test::random_state;
using test::RandomChainOptions;
using test::RandomState;

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// Twists 0, pi/2, -pi/2 or pi at random; some links with a = 0 or d = 0.
Chain axis_aligned_chain(int n, std::mt19937_64& rng) {
  RandomChainOptions o;
  o.friction = o.springs = true;
  Chain chain = random_chain(n, rng, o);
  constexpr double q = std::numbers::pi / 2;
  const double twists[] = {0, q, -q, 2 * q};
  std::uniform_int_distribution<int> pick(0, 3), coin(0, 1);
  for (Link& l : chain.links) {
    l.alpha = twists[pick(rng)];
    if (coin(rng)) l.a = 0;
    if (coin(rng)) l.d = 0;
  }
  return chain;
}

TEST(PreparedDynamics, EqualsForwardDynamicsExactly) {
  std::mt19937_64 rng(31);
  for (int n : {1, 2, 3, 7}) {
    for (const Chain& chain : {random_chain(n, rng), axis_aligned_chain(n, rng)}) {
      Workspace ws(chain), prepared(chain);
      prepare_dynamics(chain, prepared);
      Eigen::VectorXd a(n), b(n);
      for (int s = 0; s < 5; ++s) {
        const RandomState st = random_state(chain, rng);
        forward_dynamics(chain, ws, st.q, st.qd, st.tau, a);
        forward_dynamics_prepared(chain, prepared, st.q, st.qd, st.tau, b);
        EXPECT_EQ(a, b) << n << " joints";
      }
    }
  }
}

TEST(PreparedDynamics, AxisAlignedChainsAgreeWithCrbaAndRnea) {
  std::mt19937_64 rng(47);
  double worst = 0;
  for (int n : {1, 2, 3, 6, 12}) {
    for (int k = 0; k < 10; ++k) {
      const Chain chain = axis_aligned_chain(n, rng);
      ASSERT_EQ(check(chain), "");
      Workspace ws(chain);
      prepare_dynamics(chain, ws);
      Eigen::VectorXd qdd(n), qdd_crba(n), tau(n);
      for (int s = 0; s < 5; ++s) {
        const RandomState st = random_state(chain, rng);
        forward_dynamics_prepared(chain, ws, st.q, st.qd, st.tau, qdd);
        forward_dynamics_crba(chain, ws, st.q, st.qd, st.tau, qdd_crba);
        inverse_dynamics(chain, ws, st.q, st.qd, qdd, tau);
        worst = std::max({worst, rel(qdd, qdd_crba), rel(tau, st.tau)});
        ASSERT_LE(rel(qdd, qdd_crba), 1e-10) << n << " joints";
        ASSERT_LE(rel(tau, st.tau), 1e-10) << n << " joints";
      }
    }
  }
  std::cout << "axis-aligned chains: max rel. |ABA - CRBA|, |RNEA(ABA) - tau| = " << worst << "\n";
}

TEST(PreparedDynamics, PreparingAgainFollowsAChangedChain) {
  std::mt19937_64 rng(5);
  Chain chain = random_chain(4, rng);
  Workspace ws(chain), fresh(chain);
  prepare_dynamics(chain, ws);
  chain.links[2].mass *= 3;
  chain.links[1].alpha = std::numbers::pi / 2;
  chain.end_mass = 0.7;
  prepare_dynamics(chain, ws);
  const RandomState st = random_state(chain, rng);
  Eigen::VectorXd a(4), b(4);
  forward_dynamics_prepared(chain, ws, st.q, st.qd, st.tau, a);
  forward_dynamics(chain, fresh, st.q, st.qd, st.tau, b);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace clyde::blocks::arm
