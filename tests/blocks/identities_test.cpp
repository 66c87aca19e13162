// Identities every rigid chain satisfies, on random 6- and 12-link chains
// with mixed joints (Pinocchio's way of testing): M symmetric positive
// definite and equal to RNEA's columns, RNEA(ABA(tau)) = tau, ABA = CRBA
// solve, dM/dt = C + C' along qd, gravity = dV/dq, kinetic = qd' M qd / 2;
// kinematics against plain DH matrices; argument checks; no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>
#include <numbers>
#include <random>
#include <stdexcept>

#include "blocks/arm/dynamics.hpp"
#include "tests/blocks/support/random_chain.hpp"

// Counts heap allocations, for the test that the algorithms make none.
// GCC 12 sees the replaced operator delete's free() meet operator new's
// pointer and warns, wrongly: both sides are these malloc-based functions.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}
// Every unaligned form is replaced, so that a sanitizer never sees memory
// from one family freed by another.
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept {
  return operator new(size, t);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace clyde::blocks::arm {
namespace {

using test::random_chain;
using test::random_state;
using test::RandomChainOptions;
using test::RandomState;

double rel(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).norm() / std::max(want.norm(), 1e-300);
}

struct Case {
  int joints;
  RandomChainOptions options;
};

std::vector<Case> cases() {
  RandomChainOptions plain, terms;
  terms.friction = true;
  terms.springs = true;
  return {{6, plain}, {12, plain}, {6, terms}, {12, terms}};
}

constexpr int kChains = 20;   // per case
constexpr int kStates = 25;   // per chain

TEST(Identities, MassMatrixIsSymmetricPositiveDefiniteAndEqualsRneaColumns) {
  double worst = 0;
  for (const Case& c : cases()) {
    std::mt19937_64 rng(100 + c.joints);
    for (int k = 0; k < kChains; ++k) {
      const Chain chain = random_chain(c.joints, rng, c.options);
      ASSERT_EQ(check(chain), "");
      Workspace ws(chain);
      const int n = c.joints;
      Eigen::MatrixXd m(n, n), cols(n, n);
      Eigen::VectorXd tau0(n), tau(n);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      for (int s = 0; s < kStates; ++s) {
        const RandomState st = random_state(chain, rng);
        mass_matrix(chain, ws, st.q, m);
        EXPECT_EQ((m - m.transpose()).norm(), 0.0);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
        EXPECT_GT(eig.eigenvalues()[0], 0.0);
        // Column j of M: tau(qdd = e_j) - tau(qdd = 0), velocity zero.
        inverse_dynamics(chain, ws, st.q, zero, zero, tau0);
        for (int j = 0; j < n; ++j) {
          inverse_dynamics(chain, ws, st.q, zero, Eigen::VectorXd::Unit(n, j), tau);
          cols.col(j) = tau - tau0;
        }
        worst = std::max(worst, rel(m, cols));
        ASSERT_LE(rel(m, cols), 1e-12) << n << " joints";
      }
    }
  }
  std::cout << "max |M_crba - M_rnea| / |M| = " << worst << "\n";
}

TEST(Identities, InverseOfForwardDynamicsAndAbaEqualsCrba) {
  double worst_round = 0, worst_crba = 0, worst_affine = 0;
  for (const Case& c : cases()) {
    std::mt19937_64 rng(200 + c.joints);
    for (int k = 0; k < kChains; ++k) {
      const Chain chain = random_chain(c.joints, rng, c.options);
      Workspace ws(chain);
      const int n = c.joints;
      Eigen::VectorXd qdd(n), qdd_crba(n), tau(n), q_bias(n);
      Eigen::MatrixXd m(n, n);
      for (int s = 0; s < kStates; ++s) {
        const RandomState st = random_state(chain, rng);
        forward_dynamics(chain, ws, st.q, st.qd, st.tau, qdd);
        inverse_dynamics(chain, ws, st.q, st.qd, qdd, tau);
        const double round = rel(tau, st.tau);
        forward_dynamics_crba(chain, ws, st.q, st.qd, st.tau, qdd_crba);
        const double crba = rel(qdd, qdd_crba);
        // eq. 2-14: tau = M qdd + Q for any qdd.
        inverse_dynamics(chain, ws, st.q, st.qd, st.qdd, tau);
        mass_matrix(chain, ws, st.q, m);
        bias(chain, ws, st.q, st.qd, q_bias);
        const Eigen::VectorXd affine = m * st.qdd + q_bias;
        const double aff = rel(tau, affine);
        worst_round = std::max(worst_round, round);
        worst_crba = std::max(worst_crba, crba);
        worst_affine = std::max(worst_affine, aff);
        ASSERT_LE(round, 1e-10) << n << " joints";
        ASSERT_LE(crba, 1e-10) << n << " joints";
        ASSERT_LE(aff, 1e-12) << n << " joints";
      }
    }
  }
  std::cout << "max rel. |RNEA(ABA(tau)) - tau| = " << worst_round << ", |ABA - CRBA| = "
            << worst_crba << ", |RNEA - (M qdd + Q)| = " << worst_affine << "\n";
}

// Joint terms, gravity and velocity terms of Q separate as documented.
TEST(Identities, BiasSplitsIntoGravityJointTermsAndVelocityTerms) {
  std::mt19937_64 rng(7);
  RandomChainOptions o;
  o.friction = o.springs = true;
  const Chain chain = random_chain(6, rng, o);
  Workspace ws(chain);
  const RandomState st = random_state(chain, rng);
  Eigen::VectorXd q_bias(6), g(6), q_static(6);
  bias(chain, ws, st.q, st.qd, q_bias);
  gravity_torque(chain, ws, st.q, g);
  bias(chain, ws, st.q, Eigen::VectorXd::Zero(6), q_static);
  for (int i = 0; i < 6; ++i) {
    const Link& l = chain.links[i];
    EXPECT_NEAR(q_static[i], g[i] + l.spring * (st.q[i] - l.rest), 1e-12 * (1 + std::abs(g[i])));
  }
  // Without gravity and joint terms, Q is quadratic in qd.
  Chain bare = chain;
  bare.gravity.setZero();
  for (Link& l : bare.links) l.friction = l.spring = l.damper = 0;
  Eigen::VectorXd q1(6), q2(6);
  bias(bare, ws, st.q, st.qd, q1);
  bias(bare, ws, st.q, 2.5 * st.qd, q2);
  EXPECT_LE(rel(q2, 6.25 * q1), 1e-12);
}

// Pinocchio's test: dM/dt - 2C is skew-symmetric, so qd' dM/dt qd =
// 2 qd' C qd with C qd the velocity part of Q; dM/dt by central differences.
TEST(Identities, MassMatrixDerivativeMatchesCoriolis) {
  double worst = 0;
  for (const Case& c : cases()) {
    std::mt19937_64 rng(300 + c.joints);
    for (int k = 0; k < kChains; ++k) {
      const Chain chain = random_chain(c.joints, rng, c.options);
      Workspace ws(chain);
      const int n = c.joints;
      Eigen::MatrixXd mp(n, n), mm(n, n);
      Eigen::VectorXd q_bias(n), q_static(n);
      for (int s = 0; s < 5; ++s) {
        const RandomState st = random_state(chain, rng);
        const double h = 1e-6;
        mass_matrix(chain, ws, st.q + h * st.qd, mp);
        mass_matrix(chain, ws, st.q - h * st.qd, mm);
        const double lhs = st.qd.dot((mp - mm) / (2 * h) * st.qd);
        bias(chain, ws, st.q, st.qd, q_bias);
        bias(chain, ws, st.q, Eigen::VectorXd::Zero(n), q_static);
        Eigen::VectorXd joint_damping(n);
        for (int i = 0; i < n; ++i)
          joint_damping[i] = (chain.links[i].friction + chain.links[i].damper) * st.qd[i];
        const double rhs = 2 * st.qd.dot(q_bias - q_static - joint_damping);
        const double e = std::abs(lhs - rhs) / std::max(std::abs(rhs), 1.0);
        worst = std::max(worst, e);
        ASSERT_LE(e, 1e-6) << n << " joints: " << lhs << " vs " << rhs;
      }
    }
  }
  std::cout << "max |qd' dM/dt qd - 2 qd' C qd| (finite differences) = " << worst << "\n";
}

// Gravity plus springs is the gradient of the potential; the kinetic energy
// is qd' M qd / 2.
TEST(Identities, EnergyGradientsMatchTheDynamics) {
  for (const Case& c : cases()) {
    std::mt19937_64 rng(400 + c.joints);
    for (int k = 0; k < 5; ++k) {
      const Chain chain = random_chain(c.joints, rng, c.options);
      Workspace ws(chain);
      const int n = c.joints;
      Eigen::VectorXd q_static(n), grad(n);
      Eigen::MatrixXd m(n, n);
      for (int s = 0; s < 5; ++s) {
        const RandomState st = random_state(chain, rng);
        bias(chain, ws, st.q, Eigen::VectorXd::Zero(n), q_static);
        const double h = 1e-6;
        for (int i = 0; i < n; ++i) {
          const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i) * h;
          grad[i] = (potential_energy(chain, ws, st.q + e) - potential_energy(chain, ws, st.q - e)) /
                    (2 * h);
        }
        EXPECT_LE(rel(grad, q_static), 1e-7) << n << " joints";
        mass_matrix(chain, ws, st.q, m);
        const double from_m = 0.5 * st.qd.dot(m * st.qd);
        EXPECT_NEAR(kinetic_energy(chain, ws, st.q, st.qd), from_m, 1e-12 * from_m);
      }
    }
  }
}

// ^0T_n from the DH matrices of section 2.3.2.1 multiplied out directly.
TEST(Identities, KinematicsEqualsProductOfDhMatrices) {
  std::mt19937_64 rng(500);
  for (int k = 0; k < 20; ++k) {
    const Chain chain = random_chain(12, rng);
    Workspace ws(chain);
    const RandomState st = random_state(chain, rng);
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    const auto& frames = link_transforms(chain, ws, st.q);
    ASSERT_EQ(frames.size(), 12u);
    for (int i = 0; i < 12; ++i) {
      const Link& l = chain.links[i];
      const bool rev = l.joint == Link::Joint::Revolute;
      const double th = l.theta + (rev ? st.q[i] : 0), d = l.d + (rev ? 0 : st.q[i]);
      Eigen::Matrix4d rz = Eigen::Matrix4d::Identity(), tz = rz, tx = rz, rx = rz;
      rz.topLeftCorner<3, 3>() = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      tz(2, 3) = d;
      tx(0, 3) = l.a;
      rx.topLeftCorner<3, 3>() = Eigen::AngleAxisd(l.alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
      t = t * rz * tz * tx * rx;
      EXPECT_LE((frames[i].matrix() - t).norm(), 1e-12 * t.norm()) << "frame " << i + 1;
    }
    const Eigen::Vector3d want = (t * chain.end_point.homogeneous()).head<3>();
    EXPECT_LE((end_position(chain, ws, st.q) - want).norm(), 1e-12 * want.norm());
  }
}

TEST(Identities, SizesAreCheckedFirst) {
  std::mt19937_64 rng(1);
  const Chain chain = random_chain(6, rng);
  Workspace ws(chain);
  Eigen::VectorXd q6 = Eigen::VectorXd::Zero(6), q5 = Eigen::VectorXd::Zero(5), out6(6);
  Eigen::MatrixXd m6(6, 6), m5(5, 6);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([&] { inverse_dynamics(chain, ws, q5, q6, q6, out6); }),
            "q has 5 entries; the chain has 6 joints");
  EXPECT_EQ(message([&] { inverse_dynamics(chain, ws, q6, q6, q5, out6); }),
            "qdd has 5 entries; the chain has 6 joints");
  EXPECT_EQ(message([&] { forward_dynamics(chain, ws, q6, q6, q6, q5); }),
            "qdd has 5 entries; the chain has 6 joints");
  EXPECT_EQ(message([&] { forward_dynamics(chain, ws, q6, q6, q5, out6); }),
            "tau has 5 entries; the chain has 6 joints");
  EXPECT_EQ(message([&] { bias(chain, ws, q6, q5, out6); }),
            "qd has 5 entries; the chain has 6 joints");
  EXPECT_EQ(message([&] { mass_matrix(chain, ws, q6, m5); }),
            "M is 5x6; the chain has 6 joints (expected 6x6)");
  Workspace small(5);
  EXPECT_EQ(message([&] { forward_dynamics(chain, small, q6, q6, q6, out6); }),
            "the workspace is for 5 joints; the chain has 6 joints (make it with "
            "Workspace(chain))");
  Eigen::VectorXd q1 = Eigen::VectorXd::Zero(1);
  EXPECT_EQ(message([&] { gravity_torque(chain, ws, q1, out6); }),
            "q has 1 entry; the chain has 6 joints");
}

// A joint with nothing to move: the forward dynamics refuse rather than
// return infinities.
TEST(Identities, MasslessTipIsReported) {
  Chain chain;
  Link link;
  link.a = 1;
  chain.links = {link};
  Workspace ws(chain);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(1), qdd(1);
  EXPECT_THROW(forward_dynamics(chain, ws, z, z, z, qdd), std::domain_error);
  EXPECT_THROW(forward_dynamics_crba(chain, ws, z, z, z, qdd), std::domain_error);
}

TEST(Identities, OutputsMayAliasInputs) {
  std::mt19937_64 rng(8);
  RandomChainOptions o;
  o.friction = o.springs = true;
  const Chain chain = random_chain(6, rng, o);
  Workspace ws(chain);
  const RandomState st = random_state(chain, rng);
  Eigen::VectorXd want(6), x = st.tau;
  forward_dynamics(chain, ws, st.q, st.qd, st.tau, want);
  forward_dynamics(chain, ws, st.q, st.qd, x, x);
  EXPECT_EQ(x, want);
  inverse_dynamics(chain, ws, st.q, st.qd, st.qdd, want);
  x = st.qdd;
  inverse_dynamics(chain, ws, st.q, st.qd, x, x);
  EXPECT_EQ(x, want);
  bias(chain, ws, st.q, st.qd, want);
  x = st.qd;
  bias(chain, ws, st.q, x, x);
  EXPECT_EQ(x, want);
}

TEST(Identities, AlgorithmsDoNotAllocate) {
  std::mt19937_64 rng(9);
  RandomChainOptions o;
  o.friction = o.springs = true;
  const Chain chain = random_chain(12, rng, o);
  Workspace ws(chain);
  const RandomState st = random_state(chain, rng);
  Eigen::VectorXd out(12);
  Eigen::MatrixXd m(12, 12);
  const long before = g_allocations.load();
  forward_dynamics(chain, ws, st.q, st.qd, st.tau, out);
  inverse_dynamics(chain, ws, st.q, st.qd, st.qdd, out);
  bias(chain, ws, st.q, st.qd, out);
  gravity_torque(chain, ws, st.q, out);
  mass_matrix(chain, ws, st.q, m);
  forward_dynamics_crba(chain, ws, st.q, st.qd, st.tau, out);
  const double e = energy(chain, ws, st.q, st.qd);
  const Eigen::Vector3d p = end_position(chain, ws, st.q);
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0) << e << p.transpose();
}

}  // namespace
}  // namespace clyde::blocks::arm
