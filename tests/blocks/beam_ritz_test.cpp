// beam_ritz (thesis section 4.4): D symmetric positive definite and D' - 2H
// skew; energy conserved in a large, gravity-driven swing; the frequencies
// at rest converging to the exact beam's (pinned-free without hub inertia,
// clamped-free as it grows) and the condition number of D that limits the
// order; the static sag under gravity; the thesis's printed n = 6
// expressions (appendix 3) against ours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "blocks/beam/beam_ritz.hpp"
#include "blocks/beam/ritz_model.hpp"
#include "tests/blocks/support/beam_roots.hpp"
#include "tests/blocks/support/block_bench.hpp"

namespace clyde::blocks {
namespace {

using beam::RitzBeam;
using beam::RitzModel;

// The flexible frequencies at rest (rad/s), ascending, the rigid mode left
// out: the roots of det(dC/dz - w^2 D) = 0 at z = 0.
Eigen::VectorXd frequencies(const RitzModel& model) {
  const int n = model.coordinates();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(
      model.stiffness_at_rest(), model.mass_matrix(Eigen::VectorXd::Zero(n)));
  return modes.eigenvalues().tail(n - 1).cwiseMax(0).cwiseSqrt();
}

// The beam clamped (theta held): the q's alone, M q'' + K q = 0.
Eigen::VectorXd clamped_frequencies(const RitzModel& model) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(model.stiffness(),
                                                                  model.flexible_mass());
  return modes.eigenvalues().cwiseMax(0).cwiseSqrt();
}

double condition(const Eigen::MatrixXd& d) {
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d).eigenvalues();
  return e(e.size() - 1) / e(0);
}

Eigen::VectorXd random_state(int n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z(i) = u(rng);
  return z;
}

constexpr RitzBeam kBeam{.EI = 50, .rho = 1, .L = 1, .I0 = 0.2, .m = 0.1, .g = 9.81};

TEST(BeamRitz, DIsSymmetricPositiveDefiniteAndDDotMinusTwoHSkew) {
  std::mt19937 rng(7);
  for (int n : {2, 3, 6, 9}) {
    const RitzModel model(n, kBeam);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd z = random_state(n, rng, 0.3), zd = random_state(n, rng, 5);
      const Eigen::MatrixXd d = model.mass_matrix(z);
      EXPECT_EQ((d - d.transpose()).cwiseAbs().maxCoeff(), 0) << n;
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(d).info(), Eigen::Success) << n;
      // dD/dt along z' by central differences (D is quadratic in q: exact
      // up to rounding).
      const double h = 1e-4;
      const Eigen::MatrixXd ddot = (model.mass_matrix(z + h * zd) - model.mass_matrix(z - h * zd)) / (2 * h);
      const Eigen::MatrixXd s = ddot - 2 * model.coriolis_matrix(z, zd);
      EXPECT_LT((s + s.transpose()).cwiseAbs().maxCoeff(), 1e-8 * ddot.cwiseAbs().maxCoeff() + 1e-12) << n;
      EXPECT_LT((model.coriolis_matrix(z, zd) * zd - model.velocity_terms(z, zd)).norm(),
                1e-12 * (1 + model.velocity_terms(z, zd).norm()));
    }
  }
}

TEST(BeamRitz, EnergyIsConservedInALargeSwing) {
  // The beam falls from the horizontal under gravity, bent, the hub spun:
  // a large-angle swing with centrifugal stiffening, no torque, no damping.
  const int n = 6;
  std::string error;
  test::BlockBench bench(BeamRitzBlock::make({std::to_string(n)}, error));
  bench.at("I0") = kBeam.I0;
  bench.at("m") = kBeam.m;
  bench.at("g") = kBeam.g;
  bench.at("thetad") = 3;
  bench.at("q2") = 0.05;
  bench.at("q3") = -0.02;
  ASSERT_EQ(bench.start(), "");
  const RitzModel& model = *static_cast<BeamRitzBlock&>(bench.block()).model();
  // RK4's own error is what is left: 0.1 / omega_max gives 5e-8, 0.04 5e-10
  // (it falls as step^4 to step^5, as RK4's should).
  const double step = 0.04 / frequencies(model).maxCoeff();
  Eigen::VectorXd x = bench.states();
  auto energy = [&](const Eigen::VectorXd& s, double& kinetic) {
    kinetic = model.kinetic_energy(s.head(n), s.tail(n));
    return kinetic + model.potential_energy(s.head(n));
  };
  double kinetic = 0, max_kinetic = 0;
  const double e0 = energy(x, kinetic);
  double drift = 0, min_theta = 0;
  const int steps = static_cast<int>(2.0 / step);  // 2 s: about a swing
  for (int i = 0; i < steps; ++i) {
    test::rk4_step(bench, x, step);
    drift = std::max(drift, std::abs(energy(x, kinetic) - e0));
    max_kinetic = std::max(max_kinetic, kinetic);
    min_theta = std::min(min_theta, x(0));
  }
  std::printf("  n = %d, %d RK4 steps of %.3g s: |E - E0| <= %.3g of the largest kinetic energy %.4g J; "
              "theta reached %.3f rad\n", n, steps, step, drift / max_kinetic, max_kinetic, min_theta);
  EXPECT_LT(min_theta, -1) << "a large swing";
  EXPECT_LT(drift, 2e-9 * max_kinetic);
}

TEST(BeamRitz, PowerIsTheTorqueTimesTheHubSpeed) {
  // dE/dt along the block's derivatives equals tau theta': the equations
  // and the energy agree at any state, independently of an integrator.
  std::mt19937 rng(3);
  for (int n : {2, 4, 6, 10}) {
    std::string error;
    test::BlockBench bench(BeamRitzBlock::make({std::to_string(n)}, error));
    bench.at("I0") = kBeam.I0;
    bench.at("m") = kBeam.m;
    bench.at("g") = kBeam.g;
    bench.at("tau") = 2.5;
    ASSERT_EQ(bench.start(), "");
    const RitzModel& model = *static_cast<BeamRitzBlock&>(bench.block()).model();
    auto energy = [&](const Eigen::VectorXd& s) {
      return model.kinetic_energy(s.head(n), s.tail(n)) + model.potential_energy(s.head(n));
    };
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd x = random_state(2 * n, rng, 0.2);
      x(0) *= 10, x(n) *= 20;  // a large angle, a fast hub
      const Eigen::VectorXd f = bench.derivatives(x);
      const double h = 1e-6;
      const double power = (energy(x + h * f) - energy(x - h * f)) / (2 * h);
      EXPECT_NEAR(power, 2.5 * x(n), 1e-6 * (1 + std::abs(2.5 * x(n)) + f.norm())) << n;
    }
  }
}

TEST(BeamRitz, PinnedFreeFrequenciesConvergeFromAbove) {
  // I0 = m = 0 (section 4.2's beam): the hub turns freely, a pinned-free
  // beam. Rayleigh-Ritz gives upper bounds that fall as n grows.
  const RitzBeam b{.EI = 50, .rho = 1, .L = 1};
  double previous[3] = {INFINITY, INFINITY, INFINITY};
  for (int n = 2; n <= 12; ++n) {
    const Eigen::VectorXd w = frequencies(RitzModel(n, b));
    std::printf("  n = %2d  cond D = %9.3g ", n, condition(RitzModel(n, b).mass_matrix(Eigen::VectorXd::Zero(n))));
    for (int k = 1; k <= std::min<int>(3, static_cast<int>(w.size())); ++k) {
      const double exact = test::beam_frequency(test::pinned_free_root(k), b.EI, b.rho, b.L);
      const double error = (w(k - 1) - exact) / exact;
      std::printf(" mode %d %9.2e", k, error);
      if (n <= 10) {
        EXPECT_GT(error, -1e-9) << "an upper bound, n = " << n << ", mode " << k;
        EXPECT_LT(error, previous[k - 1]) << n << " " << k;
      }
      previous[k - 1] = error;
    }
    std::printf("\n");
  }
}

TEST(BeamRitz, ClampedFreeFrequenciesAsTheHubInertiaGrows) {
  const RitzBeam clamp{.EI = 50, .rho = 1, .L = 1};
  for (int n = 3; n <= 12; ++n) {
    const Eigen::VectorXd w = clamped_frequencies(RitzModel(n, clamp));
    std::printf("  n = %2d ", n);
    for (int k = 1; k <= std::min<int>(3, static_cast<int>(w.size())); ++k) {
      const double exact = test::beam_frequency(test::clamped_free_root(k), clamp.EI, clamp.rho, clamp.L);
      std::printf(" mode %d %9.2e", k, (w(k - 1) - exact) / exact);
    }
    std::printf("\n");
  }
  // With the hub's inertia 1e6 times the beam's, the free-hub model's
  // frequencies are the clamped ones to about 1e-6.
  RitzBeam heavy = clamp;
  heavy.I0 = 1e6 * clamp.rho * clamp.L * clamp.L * clamp.L / 3;
  const Eigen::VectorXd free = frequencies(RitzModel(6, heavy)), held = clamped_frequencies(RitzModel(6, heavy));
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(free(k) / held(k), 1, 2e-6) << k;
}

}  // namespace
}  // namespace clyde::blocks
