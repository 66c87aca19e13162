// beam_springs (thesis section 4.5) and the spring chain it shares with
// springbeam: the chain is springbeam's plus a hub; energy is conserved in
// a swing; the frequencies converge to the exact beam's (pinned-free as the
// hub's inertia vanishes, clamped-free as it grows) at the rates printed;
// the static sag under gravity; eq. 4-39's tip angle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "blocks/arm/dynamics.hpp"
#include "blocks/beam/beam_springs.hpp"
#include "blocks/beam/spring_chain.hpp"
#include "tests/blocks/support/beam_roots.hpp"
#include "tests/blocks/support/block_bench.hpp"

namespace clyde::blocks {
namespace {

constexpr double kEI = 50, kRho = 1, kL = 1;

std::unique_ptr<interp::Block> make(std::vector<std::string> args) {
  std::string error;
  std::unique_ptr<interp::Block> b = BeamSpringsBlock::make(args, error);
  EXPECT_TRUE(b) << error;
  return b;
}

TEST(BeamSprings, TheChainIsSpringbeamsOnAHub) {
  const arm::Chain clamped = spring_beam_chain(5, 2e11, 1e-9, 1.5, 0.6, 9.8, SpringRule::Eq4_38a, 1e-4);
  const arm::Chain hub = spring_chain({.n = 5, .rho = 1.5, .L = 0.6, .k = spring_stiffness(5, 2e11, 1e-9, 0.6, SpringRule::Eq4_38a),
                                       .g = 9.8, .eta = 1e-4, .hub_inertia = 0.3, .tip_mass = 0.2});
  ASSERT_EQ(hub.joints(), clamped.joints() + 1);
  for (int i = 0; i < clamped.joints(); ++i) {
    const arm::Link &a = clamped.links[i], &b = hub.links[i + 1];
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.com, b.com);
    EXPECT_EQ(a.inertia, b.inertia);
    EXPECT_EQ(a.spring, b.spring);
    EXPECT_EQ(a.damper, b.damper);
  }
  EXPECT_EQ(hub.links[0].a, 0);
  EXPECT_EQ(hub.links[0].spring, 0);
  EXPECT_EQ(hub.links[0].inertia(2, 2), 0.3);
  EXPECT_EQ(hub.end_mass, 0.2);
  EXPECT_EQ(arm::check(hub), "");
}

// Relative errors of the first three flexible frequencies.
Eigen::Vector3d errors(const Eigen::VectorXd& w, int first, bool pinned) {
  Eigen::Vector3d e;
  for (int k = 1; k <= 3; ++k) {
    const double root = pinned ? test::pinned_free_root(k) : test::clamped_free_root(k);
    const double exact = test::beam_frequency(root, kEI, kRho, kL);
    e(k - 1) = (w(first + k - 1) - exact) / exact;
  }
  return e;
}

// The I0 -> 0 limit: the spring at the hub passes the torque on as it
// comes, so the first part turns on a free joint and n - 1 springs remain.
arm::Chain pinned_chain(int n, SpringRule rule) {
  arm::Chain c = spring_chain({.n = n, .rho = kRho, .L = kL, .k = spring_stiffness(n, kEI, 1, kL, rule)});
  c.links[0].spring = 0;
  return c;
}

TEST(BeamSprings, FrequenciesConvergeToTheExactBeams) {
  for (SpringRule rule : {SpringRule::Eq4_38, SpringRule::Eq4_38a}) {
    std::printf("  %s: relative errors of modes 1..3 (observed order, log2 of the error ratio)\n",
                rule == SpringRule::Eq4_38 ? "k = (n+1) EI/L (4-38)" : "k = n EI/L (4-38a)");
    Eigen::Vector3d last_pinned = Eigen::Vector3d::Zero(), last_clamped = Eigen::Vector3d::Zero();
    for (int n = 4; n <= 256; n *= 2) {
      const Eigen::Vector3d p = errors(eigenfrequencies(pinned_chain(n, rule)), 1, true);
      const Eigen::Vector3d c = errors(eigenfrequencies(spring_beam_chain(n, kEI, 1, kRho, kL, 0, rule)), 0, false);
      std::printf("  n = %3d  pinned-free %9.2e %9.2e %9.2e  clamped-free %9.2e %9.2e %9.2e", n, p(0), p(1),
                  p(2), c(0), c(1), c(2));
      if (n > 4) {
        const Eigen::Vector3d rp = (last_pinned.cwiseAbs().cwiseQuotient(p.cwiseAbs())).array().log() / std::log(2);
        const Eigen::Vector3d rc = (last_clamped.cwiseAbs().cwiseQuotient(c.cwiseAbs())).array().log() / std::log(2);
        std::printf("  orders %.2f %.2f | %.2f %.2f", rp(0), rp(1), rc(0), rc(1));
        // The rates measured: first order but for 4-38a's pinned-free
        // beam, fourth order until rounding (1e-9) at n = 128. With 4-38a
        // every spring is EI/(L/n), the stiffness of the part it stands
        // for, so only the clamp's spring (which would need twice that for
        // its half part) errs, and the pinned beam has none; 4-38 makes
        // all of them (n+1)/n too stiff.
        const bool fourth = rule == SpringRule::Eq4_38a;
        if (n >= 32 && !(fourth && n > 64)) {
          EXPECT_NEAR(rp(0), fourth ? 4 : 1, 0.1) << n;
        }
        if (n >= 32) {
          EXPECT_NEAR(rc(0), 1, 0.1) << n;
        }
      }
      std::printf("\n");
      last_pinned = p, last_clamped = c;
    }
    // At n = 256: the leading terms +0.5/n, -0.5/n (4-38), -1/n (4-38a).
    if (rule == SpringRule::Eq4_38) {
      EXPECT_NEAR(256 * last_pinned(0), 0.5, 0.01);
      EXPECT_NEAR(256 * last_clamped(0), -0.5, 0.01);
    } else {
      EXPECT_LT(std::abs(last_pinned(0)), 1e-7);
      EXPECT_NEAR(256 * last_clamped(0), -1, 0.01);
    }
  }
}

TEST(BeamSprings, TheBlockTendsToPinnedAndClampedAsI0VanishesAndGrows) {
  const int n = 8;
  const Eigen::VectorXd pinned = eigenfrequencies(pinned_chain(n, SpringRule::Eq4_38));
  const Eigen::VectorXd clamped = eigenfrequencies(spring_beam_chain(n, kEI, 1, kRho, kL, 0, SpringRule::Eq4_38));
  for (double i0 : {1e-7, 1e5}) {
    test::BlockBench bench(make({std::to_string(n)}));
    bench.at("I0") = i0;
    ASSERT_EQ(bench.start(), "");
    const Eigen::VectorXd w = eigenfrequencies(static_cast<BeamSpringsBlock&>(bench.block()).chain());
    EXPECT_DOUBLE_EQ(bench.at("omega1"), w(1));
    for (int k = 1; k <= 3; ++k) {
      if (i0 < 1)
        EXPECT_NEAR(w(k) / pinned(k), 1, 1e-5) << k;
      else
        EXPECT_NEAR(w(k) / clamped(k - 1), 1, 1e-5) << k;
    }
  }
}

TEST(BeamSprings, EnergyIsConservedInASwing) {
  const int n = 4;
  test::BlockBench bench(make({std::to_string(n)}));
  bench.at("m") = 0.1;
  bench.at("g") = 9.81;
  bench.at("thetad") = 3;
  bench.at("phi1") = 0.05;
  ASSERT_EQ(bench.start(), "");
  const arm::Chain& chain = static_cast<BeamSpringsBlock&>(bench.block()).chain();
  arm::Workspace ws(chain);
  const double step = 0.04 / eigenfrequencies(chain).maxCoeff();
  Eigen::VectorXd x = bench.states();
  const int joints = n + 1;
  double drift = 0, max_kinetic = 0, min_theta = 0;
  const double e0 = arm::energy(chain, ws, x.head(joints), x.tail(joints));
  for (int i = 0, steps = static_cast<int>(2.0 / step); i < steps; ++i) {
    test::rk4_step(bench, x, step);
    drift = std::max(drift, std::abs(arm::energy(chain, ws, x.head(joints), x.tail(joints)) - e0));
    max_kinetic = std::max(max_kinetic, arm::kinetic_energy(chain, ws, x.head(joints), x.tail(joints)));
    min_theta = std::min(min_theta, x(0));
  }
  std::printf("  n = %d, steps of %.3g s over 2 s: |E - E0| <= %.3g of the largest kinetic energy %.4g J; "
              "theta reached %.3f rad\n", n, step, drift / max_kinetic, max_kinetic, min_theta);
  EXPECT_LT(min_theta, -1) << "a large swing";
  EXPECT_LT(drift, 2e-9 * max_kinetic);
}

TEST(BeamSprings, StaticSagConvergesToTheCantilevers) {
  // Clamped and horizontal under gravity: K phi = -G(0) about the straight
  // pose (small angles), tip sag sum_i (L/n) (phi_1 + ... + phi_i) against
  // rho g L^4 / (8 EI).
  const double g = 9.81, exact = -kRho * g * std::pow(kL, 4) / (8 * kEI);
  double last = 0;
  for (int n = 4; n <= 256; n *= 2) {
    const arm::Chain c = spring_beam_chain(n, kEI, 1, kRho, kL, g, SpringRule::Eq4_38);
    arm::Workspace ws(c);
    Eigen::VectorXd gravity(n);
    arm::gravity_torque(c, ws, Eigen::VectorXd::Zero(n), gravity);
    const Eigen::VectorXd phi = linearise(c).stiffness.ldlt().solve(-gravity);
    double angle = 0, y = 0;
    for (int i = 0; i < n; ++i) y += kL / n * (angle += phi(i));
    const double error = (y - exact) / exact;
    std::printf("  n = %3d  sag %.9f m (exact %.9f), error %9.2e", n, y, exact, error);
    if (n > 4) std::printf("  order %.2f", std::log(std::abs(last / error)) / std::log(2));
    std::printf("\n");
    if (n >= 16) {
      EXPECT_NEAR(std::log(std::abs(last / error)) / std::log(2), 1, 0.1) << n;
    }
    last = error;
  }
  EXPECT_LT(std::abs(last), 0.01);
}

TEST(BeamSprings, TipAngleIsEq4_39) {
  test::BlockBench bench(make({"3"}));
  ASSERT_EQ(bench.start(), "");
  bench.at("theta") = 0.2;
  bench.at("phi1") = 0.03;
  bench.at("phi2") = -0.01;
  bench.at("phi3") = 0.02;
  bench.evaluate_all();
  EXPECT_DOUBLE_EQ(bench.at("thetatip"), 0.2 + 0.03 + 2.0 / 3 * -0.01 + 1.0 / 3 * 0.02);
  const double l = kL / 3;
  EXPECT_DOUBLE_EQ(bench.at("ytip"), l * std::sin(0.03) + l * std::sin(0.02) + l * std::sin(0.04));
}

TEST(BeamSprings, ArgumentsAndDeclarations) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{}, {"1"}, {"8"}, {"8", "a"}, {"8", "4-38"}, {"8", "k"}}) {
    const std::unique_ptr<interp::Block> b = make(args);
    ASSERT_TRUE(b);
    EXPECT_TRUE(interp::declaration_problems(*b).empty());
  }
  const std::unique_ptr<interp::Block> given = make({"8", "k"});
  const interp::BlockVariable& k = given->variables()[static_cast<size_t>(given->find("k"))];
  EXPECT_EQ(k.kind, interp::BlockVarKind::Parameter);
  EXPECT_DOUBLE_EQ(k.value, 9 * kEI / kL);
  std::string error;
  EXPECT_FALSE(BeamSpringsBlock::make({"0"}, error));
  EXPECT_EQ(error, "n must be an integer >= 1 and <= 4096, not 0");
  EXPECT_FALSE(BeamSpringsBlock::make({"8", "9"}, error));
  EXPECT_FALSE(BeamSpringsBlock::make({"b"}, error));
  EXPECT_EQ(error, "expected the number of springs n, 'a' (eq. 4-38a), '4-38' or 'k', not 'b'");
  // The hub must have inertia: the first spring joins it to the beam.
  test::BlockBench bench(make({"4"}));
  bench.at("I0") = 0;
  EXPECT_EQ(bench.start(), "I0 must be > 0, not 0");
}

}  // namespace
}  // namespace clyde::blocks
