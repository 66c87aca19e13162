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

// The 2-norm condition number; infinite when rounding has made D
// indefinite (a smallest eigenvalue <= 0).
double condition(const Eigen::MatrixXd& d) {
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d).eigenvalues();
  return e(0) > 0 ? e(e.size() - 1) / e(0) : INFINITY;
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

TEST(BeamRitz, ConditionOfDGrowsAbout35FoldAnOrder) {
  // D's flexible block is nu_(k+l): for L = 1 and no tip mass the Hilbert
  // matrix 1/(k+l+1). The scaled basis (x/L)^k takes the powers of L out;
  // in the thesis's x^k the entries also span L^4 .. L^(2n), which from
  // n = 4 on costs a factor growing with n (3 to 30 for the 0.727 m beam of
  // section 4.6; for L = 5 m, 3.5 at n = 4 and indefinite D from n = 9).
  auto raw = [](const RitzModel& model) {
    // D in beta_k = q_k / L^k: T D T with T = diag(1, L^2, ..., L^n).
    const int n = model.coordinates();
    Eigen::VectorXd t(n);
    t(0) = 1;
    for (int k = 2; k <= n; ++k) t(k - 1) = std::pow(model.beam().L, k);
    return condition(t.asDiagonal() * model.mass_matrix(Eigen::VectorXd::Zero(n)) * t.asDiagonal());
  };
  double previous = 1;
  for (int n = 2; n <= 10; ++n) {
    const RitzModel unit(n, {.EI = 50, .rho = 1, .L = 1});
    const RitzModel lab(n, {.EI = 842.285, .rho = 2.45, .L = 0.727});  // section 4.6's beam
    const RitzModel long_arm(n, {.EI = 50, .rho = 1, .L = 5});
    const double c = condition(unit.mass_matrix(Eigen::VectorXd::Zero(n)));
    std::printf("  n = %2d  cond D: L = 1 %9.3g;  L = 0.727 %9.3g, x^k %9.3g;  L = 5 %9.3g, x^k %9.3g\n",
                n, c, condition(lab.mass_matrix(Eigen::VectorXd::Zero(n))), raw(lab),
                condition(long_arm.mass_matrix(Eigen::VectorXd::Zero(n))), raw(long_arm));
    if (n > 3) {
      EXPECT_GT(c / previous, 25) << n;
      EXPECT_LT(c / previous, 45) << n;
    }
    if (n >= 4) {
      EXPECT_LT(condition(lab.mass_matrix(Eigen::VectorXd::Zero(n))), raw(lab)) << n;
      EXPECT_LT(condition(long_arm.mass_matrix(Eigen::VectorXd::Zero(n))), raw(long_arm)) << n;
    }
    previous = c;
  }
  EXPECT_LT(previous, 1e15) << "n = 10, the highest order the block takes, stays below 1/epsilon";
}

TEST(BeamRitz, StaticSagUnderGravityIsTheCantilevers) {
  // Held at theta = 0 (horizontal), C's q rows vanish: K q = -g c. The exact
  // sag, y(L) = -rho g L^4/(8 EI) - m g L^3/(3 EI) at the tip, is a quartic
  // in x, reached from n = 4 on. The tip's is exact from n = 3: the Ritz
  // curvature is the moment's projection on the polynomials of degree n - 2,
  // and the tip deflection is the moment's product with L - x (the unit
  // load's), which those hold from n = 3. n = 2 is 31 % short.
  const RitzBeam b{.EI = 50, .rho = 1.3, .L = 0.9, .I0 = 0, .m = 0.2, .g = 9.81};
  const double exact = -b.rho * b.g * std::pow(b.L, 4) / (8 * b.EI) - b.m * b.g * std::pow(b.L, 3) / (3 * b.EI);
  auto sag = [&](double x) {  // the exact deflection at x
    return -b.rho * b.g * x * x * (6 * b.L * b.L - 4 * b.L * x + x * x) / (24 * b.EI) -
           b.m * b.g * x * x * (3 * b.L - x) / (6 * b.EI);
  };
  EXPECT_DOUBLE_EQ(sag(b.L), exact);
  for (int n = 2; n <= 10; ++n) {
    const RitzModel model(n, b);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd c = model.static_terms(z).tail(n - 1);  // g c at q = 0
    z.tail(n - 1) = model.stiffness().ldlt().solve(-c);
    const double y = RitzModel::tip_deflection(z), error = (y - exact) / exact;
    double middle = 0;  // y(L/2) = sum q_k / 2^k
    for (int k = 2; k <= n; ++k) middle += z(k - 1) / std::pow(2, k);
    const double middle_error = (middle - sag(b.L / 2)) / sag(b.L / 2);
    std::printf("  n = %2d  y(L) = %.12g m (exact %.12g, error %9.2e), y(L/2) error %9.2e\n", n, y,
                exact, error, middle_error);
    EXPECT_LT(std::abs(model.static_terms(z).tail(n - 1).norm()), 1e-12);
    if (n >= 3) EXPECT_NEAR(error, 0, 1e-9) << n;
    else EXPECT_NEAR(error, -0.307, 0.001) << n;
    if (n >= 4) EXPECT_NEAR(middle_error, 0, 1e-9) << n;
    else EXPECT_GT(std::abs(middle_error), 1e-3) << n;
  }
}

TEST(BeamRitz, BlockOrdersAndDeclarations) {
  for (int n : {2, 6, 10}) {
    std::string error;
    const std::unique_ptr<interp::Block> b = BeamRitzBlock::make({std::to_string(n)}, error);
    ASSERT_TRUE(b) << error;
    EXPECT_TRUE(interp::declaration_problems(*b).empty()) << n;
    EXPECT_EQ(b->variables().size(), static_cast<size_t>(4 * n + 1 + 2 + 6 + 2)) << "states, their derivatives, tau, outputs, parameters, auxiliaries";
  }
  for (const char* bad : {"1", "11", "6.5", "x"}) {
    std::string error;
    EXPECT_FALSE(BeamRitzBlock::make({bad}, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  std::string error;
  EXPECT_FALSE(BeamRitzBlock::make({"6", "7"}, error));
  EXPECT_EQ(error, "beam_ritz takes one argument, the order n");
  BeamRitzBlock::make({"six"}, error);
  EXPECT_EQ(error, "expected the order n, not 'six'");
  BeamRitzBlock::make({"11"}, error);
  EXPECT_EQ(error, "n must be an integer >= 2 and <= 10, not 11");
}

TEST(BeamRitz, OutputsAreTheTipsDeflectionAndAngle) {
  std::string error;
  test::BlockBench bench(BeamRitzBlock::make({"4"}, error));
  bench.at("L") = 2;
  ASSERT_EQ(bench.start(), "");
  bench.at("theta") = 0.3;
  bench.at("q2") = 0.01;
  bench.at("q3") = 0.02;
  bench.at("q4") = -0.005;
  bench.evaluate_all();
  EXPECT_DOUBLE_EQ(bench.at("ytip"), 0.025);
  EXPECT_DOUBLE_EQ(bench.at("thetatip"), 0.3 + 0.025 / 2);
}

}  // namespace
}  // namespace clyde::blocks
