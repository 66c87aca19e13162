// The exact beam (thesis section 4.2): its transfer functions against an
// independent 100-digit evaluation of the thesis's own formulation, its
// poles and zeros against the thesis's table 4.2.2 and the limits that
// identify them (pinned-free, clamped-free, the rigid body), and its modal
// expansion converging to it.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "blocks/beam/cantilever_modes.hpp"
#include "blocks/beam/exact_analysis.hpp"
#include "blocks/beam/frequency_equations.hpp"
#include "tests/blocks/support/beam_reference.hpp"

namespace clyde::blocks::beam {
namespace {

using C = std::complex<double>;

double rel(C got, C want) { return std::abs(got - want) / std::abs(want); }

// The experimental beam of section 4.6 with a hub and a tip mass, and the
// thesis's unit beam: two shapes of every term of the equations.
const BeamParameters kLoaded{.EI = 842.285, .rho = 2.45, .L = 0.727, .I0 = 0.02, .m = 0.15};
const BeamParameters kUnit{};

// True when s lies within `gap` (relative) of one of the channel's zeros.
bool near_zero(const BeamParameters& p, Channel c, C s, double gap) {
  for (C z : channel_zeros(p, c, 60))
    if (std::abs(s - z) < gap * std::abs(s)) return true;
  return false;
}

void expect_matches_reference(const BeamParameters& p, C s) {
  const Channels got = exact_response(p, s);
  const test::BeamReference want = test::beam_reference(p.EI, p.rho, p.L, p.I0, p.m, s);
  const C channels[3][2] = {{got.theta, want.theta},
                            {got.deflection, want.deflection},
                            {got.tip_angle, want.tip_angle}};
  for (int c = 0; c < 3; ++c) {
    // Relative accuracy is meaningless at a zero of the channel itself.
    if (near_zero(p, static_cast<Channel>(c), s, 1e-3)) continue;
    EXPECT_LT(rel(channels[c][0], channels[c][1]), 1e-10)
        << "channel " << c << " at s = " << s << ": " << channels[c][0] << " vs " << channels[c][1];
  }
}

TEST(BeamExact, MatchesTheHundredDigitReferenceUpTo1e5) {
  // A log grid on the imaginary axis, on rays off it, and on the real axis.
  for (const BeamParameters& p : {kUnit, kLoaded})
    for (double angle : {0.5, 0.45, 0.3, 0.1, 0.0})  // arg s / pi
      for (double w = 0.011; w <= 1.01e5; w *= 1.37)
        expect_matches_reference(p, std::polar(w, angle * std::numbers::pi));
}

TEST(BeamExact, IsContinuousWhereItsTwoRepresentationsMeet) {
  // |z| = 16 is where the power series hand over to the exponentials.
  const double w16 = 4 * std::sqrt(kLoaded.EI / kLoaded.rho) / (kLoaded.L * kLoaded.L);
  for (double angle : {0.5, 0.25, 0.0})
    for (double f : {1 - 1e-12, 1 + 1e-12}) expect_matches_reference(kLoaded, std::polar(w16 * f, angle * std::numbers::pi));
}

TEST(BeamExact, TendsToTheRigidBodyAtLowFrequency) {
  for (const BeamParameters& p : {kUnit, kLoaded}) {
    const double It = p.total_inertia();
    for (double w : {1e-2, 1e-4, 1e-6}) {
      const C s(0.3 * w, w);
      const Channels g = exact_response(p, s);
      // The next term of G is a constant, so the error is O(s^2).
      EXPECT_NEAR(std::abs(g.tip_angle * It * s * s - 1.0), 0, 10 * w * w);
      EXPECT_NEAR(std::abs(g.theta * It * s * s - 1.0), 0, 10 * w * w);
    }
  }
}

// Thesis table 4.2.2 (L = rho = 1, I0 = m = 0): the first flexible poles of
// G (j omega) and its first zeros (real, +-), as printed.
struct Printed {
  double EI, poles[2], zeros[2];
};
const Printed kTable[] = {{50, {109.02, 355.30}, {79.10, 427.46}},
                          {100, {154.18, 499.65}, {111.87, 604.52}},
                          {200, {218.05, 706.61}, {158.20, 854.90}},
                          {300, {267.05, 865.42}, {193.80, 1047.1}}};

TEST(BeamExact, ReproducesTheThesisTableOfPolesAndZeros) {
  for (const Printed& row : kTable) {
    BeamParameters p;
    p.EI = row.EI;
    const ExactAnalysis a = [&] {
      ExactAnalysis x(0, {1, 2, 3});
      x.set(p);
      return x;
    }();
    const std::vector<C> poles = a.poles(6), zeros = a.zeros(2, 0, 4);
    ASSERT_EQ(poles.size(), 6u);
    ASSERT_EQ(zeros.size(), 4u);
    EXPECT_EQ(poles[0], C(0)) << "the rigid body's double pole";
    EXPECT_EQ(poles[1], C(0));
    for (int k = 0; k < 2; ++k) {
      const C pole = poles[static_cast<size_t>(2 + 2 * k)], zero = zeros[static_cast<size_t>(2 * k)];
      EXPECT_EQ(pole.real(), 0);
      EXPECT_EQ(zero.imag(), 0) << "G's zeros are real";
      EXPECT_EQ(poles[static_cast<size_t>(3 + 2 * k)], std::conj(pole));
      EXPECT_EQ(zeros[static_cast<size_t>(1 + 2 * k)], -zero);
      // The printed digits, except three the thesis got wrong: EI = 50's
      // second pole is 353.30 (misprinted 355.30; sqrt 2 times EI = 100's
      // 499.65), and MATLAB's zeros for EI = 200, 300 are 0.016 and 0.042
      // off (zeros scale as sqrt EI: 79.1015 sqrt 4 = 158.203, sqrt 6 = 193.758).
      const bool misprint = row.EI == 50 && k == 1;
      EXPECT_NEAR(pole.imag(), misprint ? 353.30 : row.poles[k], 0.006) << "EI " << row.EI;
      const double printed = row.zeros[k] > 1000 ? 0.06 : 0.006;  // 1047.1: one decimal
      const double zero_slack = (row.EI == 200 && k == 1) ? 0.02 : (row.EI == 300 && k == 0) ? 0.045 : printed;
      EXPECT_NEAR(zero.real(), row.zeros[k], zero_slack) << "EI " << row.EI;
    }
  }
}

TEST(BeamExact, PolesArePinnedFreeWithoutHubAndTip) {
  const std::vector<double> x = real_roots(&pinned_free, 10, 0.1, 40);
  const std::vector<double> w = flexible_frequencies(kUnit, 10);
  ASSERT_EQ(w.size(), 10u);
  for (size_t k = 0; k < w.size(); ++k)
    EXPECT_NEAR(w[k], x[k] * x[k] * kUnit.frequency_scale(), 1e-12 * w[k]);
  // And G is infinite there: its characteristic determinant vanishes.
  EXPECT_GT(std::abs(exact_response(kUnit, C(0, w[0] * (1 + 1e-9))).tip_angle),
            1e5 * std::abs(exact_response(kUnit, C(0, w[0] * (1 + 1e-3))).tip_angle));
}

TEST(BeamExact, PolesTendToClampedFreeAsTheHubGrows) {
  const std::vector<double> x = real_roots(&clamped_free, 3, 0.1, 20);
  double previous = 1;
  for (double I0 : {1.0, 10.0, 100.0, 1e4, 1e6}) {
    BeamParameters p;
    p.I0 = I0;
    const std::vector<double> w = flexible_frequencies(p, 3);
    const double error = w[0] / (x[0] * x[0] * p.frequency_scale()) - 1;
    EXPECT_GT(error, 0) << "the hub's finite inertia raises the frequency";
    EXPECT_LT(error, previous) << "I0 = " << I0;
    previous = error;
  }
  EXPECT_LT(previous, 1e-6);
}

TEST(BeamExact, HubAngleZerosAreTheClampedBeamsFrequencies) {
  // G1 = Theta/Gamma vanishes where the beam can vibrate with the hub held
  // still: the cantilever's frequencies (and with a tip mass, the clamped
  // beam's with that mass). The thesis's "G1 has no zeros" is wrong.
  for (const BeamParameters& p : {kUnit, kLoaded}) {
    const double Mt = p.tip_ratio();
    const std::vector<double> x = real_roots(
        [&](double v) { return hub_beam_tip(v, 1e250, Mt); }, 4, 0.1, 30);  // I0 -> infinity
    const std::vector<C> zeros = channel_zeros(p, Channel::Theta, 8);
    ASSERT_EQ(zeros.size(), 8u);
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(zeros[2 * k].real(), 0);
      EXPECT_NEAR(zeros[2 * k].imag(), x[k] * x[k] * p.frequency_scale(), 1e-9 * zeros[2 * k].imag());
    }
  }
}

TEST(BeamExact, TipAngleZerosDependOnTheBeamAlone) {
  // G vanishes where y(L) + L theta = 0 with no tip shear: W(0) = W(1) =
  // W''(1) = W'''(1) = 0, i.e. tan k = -tanh k with k = x / sqrt 2, for any
  // hub and tip mass.
  BeamParameters loaded = kUnit;
  loaded.I0 = 3;
  loaded.m = 0.7;
  const std::vector<double> k = real_roots([](double v) { return std::sin(v) * std::cosh(v) + std::cos(v) * std::sinh(v); }, 5, 0.1, 30);
  for (const BeamParameters& p : {kUnit, loaded}) {
    const std::vector<C> zeros = channel_zeros(p, Channel::TipAngle, 10);
    ASSERT_EQ(zeros.size(), 10u);
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(zeros[2 * i].imag(), 0);
      EXPECT_NEAR(zeros[2 * i].real(), 2 * k[i] * k[i] * p.frequency_scale(), 1e-9 * zeros[2 * i].real());
    }
  }
}

TEST(BeamExact, TheReferenceVanishesAtEveryZeroFound) {
  // Each channel's zeros, on either axis, checked by the 100-digit
  // formulation: there it is 1e-9 of its size 1 % away.
  for (const BeamParameters& p : {kUnit, kLoaded})
    for (int c = 0; c < 3; ++c)
      for (C z : channel_zeros(p, static_cast<Channel>(c), 12)) {
        auto value = [&](C s) {
          const test::BeamReference r = test::beam_reference(p.EI, p.rho, p.L, p.I0, p.m, s);
          return std::abs(c == 0 ? r.theta : c == 1 ? r.deflection : r.tip_angle);
        };
        EXPECT_LT(value(z), 1e-9 * value(z * 1.01)) << "channel " << c << ", zero " << z;
      }
}

// How many zeros minus poles of a channel lie inside the square
// [lo, hi] x [lo, hi] of the first quadrant: the winding of G around it.
double winding(const BeamParameters& p, Channel c, double lo, double hi) {
  const int points = 8000;  // an edge: steps far below the distance lo to the poles
  const C corners[5] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}, {lo, lo}};
  double total = 0;
  C previous = channel_value(exact_response(p, corners[0]), c);
  for (int e = 0; e < 4; ++e)
    for (int i = 1; i <= points; ++i) {
      const C g = channel_value(
          exact_response(p, corners[e] + (corners[e + 1] - corners[e]) * (double(i) / points)), c);
      total += std::arg(g / previous);
      previous = g;
    }
  return total / (2 * std::numbers::pi);
}

TEST(BeamExact, TheAxesHoldEveryZeroOfTheTorquedBeam) {
  // G is analytic off the imaginary axis, so a zero winding of each channel
  // around the quadrant's square means no zero there: the axes, where
  // channel_zeros looks first, hold them all (up to |s| ~ 3000 here).
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(winding(kLoaded, static_cast<Channel>(c), 5, 3000), 0, 1e-6) << "channel " << c;
  // Not so the beam forced at its tip: its deflection has a zero off the
  // axes (one of four, +-sigma +-j omega), which channel_zeros finds too.
  BeamParameters tip = kLoaded;
  tip.a = tip.L;
  EXPECT_NEAR(winding(tip, Channel::Deflection, 5, 3000), 1, 1e-6);
  int off_axis = 0;
  for (C z : channel_zeros(tip, Channel::Deflection, 40)) {
    if (z.real() == 0 || z.imag() == 0) continue;
    ++off_axis;
    EXPECT_NEAR(std::abs(z.real()), 192.81, 0.01);
    EXPECT_NEAR(std::abs(z.imag()), 1304.20, 0.01);
    // Section 4.3's model, forced by virtual work, nearly vanishes there too.
    const ModalModel mm = modal_model(tip, 64);
    auto modal = [&](C s) {
      const Eigen::MatrixXcd Z = s * s * mm.mass.cast<C>() + mm.stiffness.cast<C>();
      return std::abs((mm.outputs.row(1).cast<C>() * Z.partialPivLu().solve(mm.input.cast<C>()))(0));
    };
    EXPECT_LT(modal(z), 1e-3 * modal(z * 1.01));
  }
  EXPECT_EQ(off_axis, 4);
}

TEST(BeamExact, ModalExpansionConvergesToG) {
  // C (sI - A)^-1 B of the expansion with N modes against G off the poles;
  // the error falls as N^-3 for the unit beam (measured 6.0e-4, 8.7e-5,
  // 1.2e-5 at N = 8, 16, 32 for G(50 j)).
  for (const BeamParameters& p : {kUnit, kLoaded}) {
    double previous = 1;
    for (int n : {4, 8, 16, 32}) {
      const interp::StateSpace ss = modal_state_space(p, n);
      const C s(0, 50);
      const Eigen::MatrixXcd Z =
          s * Eigen::MatrixXcd::Identity(ss.A.rows(), ss.A.rows()) - ss.A.cast<C>();
      const Eigen::VectorXcd y = ss.C.cast<C>() * Z.partialPivLu().solve(ss.B.cast<C>());
      const double error = rel(y(2), exact_response(p, s).tip_angle);
      EXPECT_LT(error, previous / 4) << "N = " << n;
      previous = error;
    }
    EXPECT_LT(previous, 2e-5);
  }
}

TEST(BeamExact, ResiduesAreThoseOfG) {
  // Near a pole G is R/(s^2 + omega^2) plus something regular.
  const std::vector<double> w = flexible_frequencies(kLoaded, 2);
  const double R = residue(kLoaded, Channel::TipAngle, w[1], 0.25 * (w[1] - w[0]));
  const C s(0, w[1] * (1 + 1e-7));
  const C g = exact_response(kLoaded, s).tip_angle;
  EXPECT_NEAR((g * (s * s + w[1] * w[1])).real() / R, 1, 1e-5);
}

TEST(BeamExact, TheForcedBeamTendsToTheHubTorqueAsTheForceNearsTheHinge) {
  // Fig. 4.23: tau/a at x = a has the torque's moment; as a -> 0 the beam
  // between hinge and force shrinks away, and the difference with it, O(a).
  for (double w : {30.0, 300.0, 3000.0}) {
    const C s(0.05 * w, w);
    const C hub = exact_response(kLoaded, s).tip_angle;
    double previous = 0;
    for (double a : {1e-3, 1e-4, 1e-5}) {
      BeamParameters p = kLoaded;
      p.a = a;
      const double error = rel(exact_response(p, s).tip_angle, hub);
      if (previous > 0) {
        EXPECT_NEAR(previous / error, 10, 0.5) << "a = " << a << ", omega = " << w;
      }
      previous = error;
    }
  }
}

TEST(BeamExact, TheForcedBeamAgreesWithTheModalModelsVirtualWork) {
  // The particular solutions of the point force against section 4.3's
  // model, forced through Phi_r(a)/a, with 64 modes (good to 1e-6 here).
  for (double a : {0.05, 0.4, kLoaded.L}) {
    BeamParameters p = kLoaded;
    p.a = a;
    const ModalModel mm = modal_model(p, 64);
    for (double w : {30.0, 300.0}) {
      const C s(0.05 * w, w);
      const Eigen::MatrixXcd Z = s * s * mm.mass.cast<C>() + mm.stiffness.cast<C>();
      const C modal = (mm.outputs.row(2).cast<C>() * Z.partialPivLu().solve(mm.input.cast<C>()))(0);
      EXPECT_LT(rel(exact_response(p, s).tip_angle, modal), 1e-5) << "a = " << a << ", omega = " << w;
    }
  }
}

TEST(BeamExact, TheForcedBeamKeepsTheRigidBodyAndThePoles) {
  BeamParameters p = kLoaded;
  p.a = 0.3;
  const C s(1e-4, 1e-4);
  EXPECT_NEAR(std::abs(exact_response(p, s).tip_angle * p.total_inertia() * s * s), 1, 1e-6);
  const std::vector<double> w = flexible_frequencies(p, 1);
  EXPECT_GT(std::abs(exact_response(p, C(0, w[0] * (1 + 1e-9))).tip_angle),
            1e5 * std::abs(exact_response(p, C(0, w[0] * (1 + 1e-3))).tip_angle));
}

TEST(BeamExact, ForcedSeriesAndExponentialsAgree) {
  // The forced beam's two particular solutions (Krylov S3, Green's
  // function) meet at |z| = 16 too.
  BeamParameters p = kLoaded;
  p.a = 0.4;
  const double w16 = 4 * std::sqrt(p.EI / p.rho) / (p.L * p.L);
  for (double angle : {0.5, 0.25, 0.0}) {
    const C below = exact_response(p, std::polar(w16 * (1 - 1e-13), angle * std::numbers::pi)).tip_angle;
    const C above = exact_response(p, std::polar(w16 * (1 + 1e-13), angle * std::numbers::pi)).tip_angle;
    EXPECT_LT(rel(above, below), 1e-11) << angle;
  }
}

}  // namespace
}  // namespace clyde::blocks::beam
