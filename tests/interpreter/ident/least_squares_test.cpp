// Least squares through state-variable filters (interpreter/ident): the
// filters against their closed-form responses, recovery of the DC motor's
// known parameters where the regressors are exact (to rounding) and where
// they come from sampled smooth signals (a bias of second order in the
// sample interval), fixed parameters, standard errors under noise, and the
// condition number and rank of poor data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "interpreter/ident/dcmotor_structure.hpp"
#include "interpreter/ident/least_squares.hpp"
#include "interpreter/ident/state_variable_filter.hpp"
#include "tests/interpreter/ident/motor_data.hpp"

namespace clyde::test {
namespace {

using interp::Hold;

constexpr double kH = 1.0 / 256;  // the DSC-1's sample interval
constexpr int kN = 2049;          // 8 s

interp::LeastSquaresFit fit(const interp::MotorData& d, interp::MotorHolds holds, double bandwidth = 20,
                            std::vector<std::optional<double>> fixed = std::vector<std::optional<double>>(5)) {
  const interp::Regression r =
      interp::dcmotor_regression(d, interp::StateVariableFilter(bandwidth), holds, std::move(fixed));
  std::string why;
  auto f = interp::fit_least_squares(r, why);
  EXPECT_TRUE(f) << why;
  return f ? *f : interp::LeastSquaresFit{};
}

// The largest error relative to max(|true|, 1) (a0 = 0 has no relative error).
double worst_error(const interp::LeastSquaresFit& f, const Theta& th) {
  const std::vector<double> truth = theta_vector(th);
  double worst = 0;
  for (size_t j = 0; j < truth.size(); ++j)
    worst = std::max(worst, std::abs(f.theta(static_cast<Eigen::Index>(j)) - truth[j]) /
                                std::max(1.0, std::abs(truth[j])));
  return worst;
}

TEST(StateVariableFilter, HeldStepAndInterpolatedRampMatchTheClosedForms) {
  const double W = 20;
  const interp::StateVariableFilter f(W);
  std::vector<double> t, one, ramp;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(k * kH);
    one.push_back(1);
    ramp.push_back(k * kH);
  }
  // A unit step through (1 + s/W)^-2: 1 - e^{-W t}(1 + W t); times s and s^2.
  const interp::FilteredSignal s = f.run(t, one, Hold::Zero);
  // A ramp through it: t - 2/W + e^{-W t}(t + 2/W); times s: the step response.
  const interp::FilteredSignal r = f.run(t, ramp, Hold::Linear);
  for (size_t k = 0; k < t.size(); ++k) {
    const double e = std::exp(-W * t[k]);
    EXPECT_NEAR(s.f0[k], 1 - e * (1 + W * t[k]), 1e-13);
    EXPECT_NEAR(s.f1[k], W * W * t[k] * e, 1e-11);
    EXPECT_NEAR(s.f2[k], W * W * e * (1 - W * t[k]), 1e-10);
    EXPECT_NEAR(r.f0[k], t[k] - 2 / W + e * (t[k] + 2 / W), 1e-13);
    EXPECT_NEAR(r.f1[k], 1 - e * (1 + W * t[k]), 1e-13);
  }
}

// All signals piecewise constant between the samples: the zero-order-hold
// filters are exact there, so all five parameters (a0 = a1 = 0 among them)
// come back to rounding: a backward-stable QR's error is about the
// condition number (1e4 here) times eps times sqrt(N) (45), 1e-10;
// measured 5e-16.
TEST(DcmotorLeastSquares, ExactRegressorsRecoverThetaToRounding) {
  const Theta th{0, 0, 0.5, 26, 10};
  const interp::LeastSquaresFit f = fit(held_a2_motor(th, kH, kN), {Hold::Zero, Hold::Zero});
  EXPECT_LT(worst_error(f, th), 1e-10) << f.theta.transpose();
  EXPECT_LT(f.rms_residual, 1e-10);
  EXPECT_EQ(f.samples, kN);
  EXPECT_EQ(f.free_parameters, 5);
  EXPECT_GT(f.condition, 1);
}

// Smooth signals sampled every h and interpolated linearly: u and the
// friction indicators are held alike (so the friction's jumps between
// samples cancel), and what remains is the interpolation error of y and u,
// of order h^2 y''''/8. Thesis section 6.2.3's motor at 256 Hz: every
// estimate within 3e-3 of the truth (relative, absolute for values below
// 1; measured 1.16e-3, a2 = 0.5 coming out 0.49884), and halving h divides
// the error by 4 (measured 4.02).
TEST(DcmotorLeastSquares, SampledSmoothDataBiasIsSecondOrderInTheInterval) {
  const interp::LeastSquaresFit coarse = fit(smooth_motor(kThesisMotor, kH, kN), {Hold::Linear, Hold::Linear});
  const interp::LeastSquaresFit fine =
      fit(smooth_motor(kThesisMotor, kH / 2, 2 * kN - 1), {Hold::Linear, Hold::Linear});
  const double e1 = worst_error(coarse, kThesisMotor), e2 = worst_error(fine, kThesisMotor);
  EXPECT_LT(e1, 3e-3) << coarse.theta.transpose();
  EXPECT_GT(e1 / e2, 3.5) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 4.5) << e1 << " " << e2;
}

// A staircase y (the zero-order hold of a smooth angle) biases the fit at
// first order: its jumps reach s^2 y/C whole at the next sample (measured
// 0.18, against 1.2e-3 interpolated).
TEST(DcmotorLeastSquares, HeldSmoothOutputBiasesTheFitAtFirstOrder) {
  const interp::LeastSquaresFit linear = fit(smooth_motor(kThesisMotor, kH, kN), {Hold::Linear, Hold::Linear});
  const interp::LeastSquaresFit held = fit(smooth_motor(kThesisMotor, kH, kN), {Hold::Zero, Hold::Zero});
  EXPECT_GT(worst_error(held, kThesisMotor), 30 * worst_error(linear, kThesisMotor));
}

TEST(DcmotorLeastSquares, AFixedParameterMovesToTheLeftHandSide) {
  // Fixed at its true value: the others as free, its error 0 and reported so.
  const Theta th{0, 0, 0.5, 26, 10};
  std::vector<std::optional<double>> fixed(5);
  fixed[2] = 0.5;
  interp::LeastSquaresFit f = fit(held_a2_motor(th, kH, kN), {Hold::Zero, Hold::Zero}, 20, fixed);
  EXPECT_LT(worst_error(f, th), 1e-9);
  EXPECT_EQ(f.free_parameters, 4);
  EXPECT_TRUE(f.fixed[2]);
  EXPECT_EQ(f.theta(2), 0.5);
  EXPECT_EQ(f.standard_error(2), 0);
  // a2 = 0 (the thesis's second fit) on a motor without a2.
  const Theta no_a2{0.8, 3, 0, 26, 10};
  fixed[2] = 0.0;
  f = fit(smooth_motor(no_a2, kH, kN), {Hold::Linear, Hold::Linear}, 20, fixed);
  EXPECT_LT(worst_error(f, no_a2), 3e-3) << f.theta.transpose();
  EXPECT_EQ(f.theta(2), 0);
  // Fixed at a wrong value, the fit moves the others and the residual grows.
  fixed[2] = 0.3;
  const interp::LeastSquaresFit wrong = fit(smooth_motor(no_a2, kH, kN), {Hold::Linear, Hold::Linear}, 20, fixed);
  EXPECT_GT(wrong.rms_residual, 10 * f.rms_residual);
}

// White noise (sd 5) on the measured input: an equation error filtered by
// 1/C, so correlated over a few 1/(W h) samples, which the standard errors
// must allow for. Seeded Monte Carlo of 60 data sets: the truth inside
// estimate +- 1.96 standard errors.
TEST(DcmotorLeastSquares, NoiseGivesStandardErrorsThatCoverTheTruth) {
  const Theta th = kThesisMotor;
  const std::vector<double> truth = theta_vector(th);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 5.0);
  const int runs = 60;
  int inside = 0, total = 0;
  double worst_z = 0;
  int white_inside = 0;
  for (int m = 0; m < runs; ++m) {
    interp::MotorData d = smooth_motor(th, kH, kN);
    for (double& u : d.u) u += noise(rng);
    const interp::LeastSquaresFit f = fit(d, {Hold::Linear, Hold::Linear});
    for (size_t j = 0; j < 5; ++j, ++total) {
      const double z = std::abs(f.theta(static_cast<Eigen::Index>(j)) - truth[j]) /
                       f.standard_error(static_cast<Eigen::Index>(j));
      worst_z = std::max(worst_z, z);
      inside += z < 1.96;
      const double zw = std::abs(f.theta(static_cast<Eigen::Index>(j)) - truth[j]) /
                        f.white_standard_error(static_cast<Eigen::Index>(j));
      white_inside += zw < 1.96;
    }
  }
  const double coverage = static_cast<double>(inside) / total;
  const double white_coverage = static_cast<double>(white_inside) / total;
  std::printf("coverage of the 95 %% intervals: %.3f (white-noise errors: %.3f), largest |error|/se %.2f\n",
              coverage, white_coverage, worst_z);
  // Measured 0.900 of nominal 0.95: Newey-West errors run a little small
  // on 2049 samples (the Bartlett taper and the residuals standing in for
  // the errors); sigma^2 (R^T R)^-1 alone covers 0.21.
  EXPECT_GT(coverage, 0.85);
  EXPECT_LT(coverage, 0.99);
  EXPECT_LT(white_coverage, 0.5);
  EXPECT_LT(worst_z, 5);
}

// One tone in y makes y'' = -omega^2 y: the columns of a0 and a2 nearly
// agree (only the filters' start tells them apart), and the condition
// number says so.
TEST(DcmotorLeastSquares, AnIllConditionedCaseReportsItsConditionNumber) {
  interp::MotorData d;
  const double w = 2 * M_PI * 0.5;
  for (int k = 0; k < kN; ++k) {
    const double t = k * kH, y = 2 * (1 - std::cos(w * t)), v = 2 * w * std::sin(w * t);
    d.t.push_back(t);
    d.y.push_back(y);
    d.speed.push_back(v);
    d.u.push_back(0.8 * 2 * w * w * std::cos(w * t) + 3 * v + 0.5 * y + 26 * forwards_of(v) + 10 * backwards_of(v));
  }
  const interp::LeastSquaresFit one = fit(d, {Hold::Linear, Hold::Linear});
  const interp::LeastSquaresFit two = fit(smooth_motor(kThesisMotor, kH, kN), {Hold::Linear, Hold::Linear});
  EXPECT_GT(one.condition, 20 * two.condition) << one.condition << " " << two.condition;
}

// Never turning backwards: sigma- is 0 throughout, and f2 is not determined.
TEST(DcmotorLeastSquares, RankDeficientDataNameTheUndeterminedParameter) {
  interp::MotorData d = held_a2_motor({0, 0, 0.5, 26, 10}, kH, kN);
  for (double& w : d.speed) w = std::abs(w) + 0.1;
  const interp::Regression r =
      interp::dcmotor_regression(d, interp::StateVariableFilter(20), {Hold::Zero, Hold::Zero}, std::vector<std::optional<double>>(5));
  std::string why;
  EXPECT_FALSE(interp::fit_least_squares(r, why));
  EXPECT_NE(why.find("the data do not determine f2"), std::string::npos) << why;
  // Fixed, f2 leaves the others determined.
  std::vector<std::optional<double>> fixed(5);
  fixed[4] = 0.0;
  EXPECT_TRUE(interp::fit_least_squares(interp::dcmotor_regression(d, interp::StateVariableFilter(20), {Hold::Zero, Hold::Zero}, fixed), why)) << why;
}

// The thesis's situation: a sampled controller's drive, held exactly, and
// an angle measured at the samples. The default holds (u held, y
// interpolated) leave two errors: y's interpolation (order h^2) and the
// direction sampled at t_k while the friction switched inside the interval
// (order h (f1 + f2) a reversal). Measured at 256 Hz: 4.5e-3 (a2 0.4956),
// 2.1e-3 with the direction from y's slope (the interval's mean speed);
// interpolating u gives 4.2e-2, holding y 0.20.
TEST(DcmotorLeastSquares, HeldDriveWithTheDefaultHoldsComesClose) {
  interp::MotorData d;
  ASSERT_NO_THROW(d = held_drive_motor(kThesisMotor, kH, kN));
  const interp::LeastSquaresFit best = fit(d, {});
  const interp::LeastSquaresFit linear_u = fit(d, {Hold::Linear, Hold::Linear});
  const interp::LeastSquaresFit held_y = fit(d, {Hold::Zero, Hold::Zero});
  const double e = worst_error(best, kThesisMotor);
  d.speed.clear();
  const interp::LeastSquaresFit slope = fit(d, {});
  std::printf("held drive: default holds %.3g, u interpolated %.3g, y held %.3g, no speed %.3g\n", e,
              worst_error(linear_u, kThesisMotor), worst_error(held_y, kThesisMotor),
              worst_error(slope, kThesisMotor));
  EXPECT_LT(e, 0.01) << best.theta.transpose();
  EXPECT_GT(worst_error(linear_u, kThesisMotor), 2 * e);
  EXPECT_GT(worst_error(held_y, kThesisMotor), 2 * e);
  EXPECT_LT(worst_error(slope, kThesisMotor), 0.01) << slope.theta.transpose();
}

}  // namespace
}  // namespace clyde::test
