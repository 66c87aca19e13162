// Poles, zeros, frequency and time responses of three small systems against
// answers worked by hand (linear_systems.hpp): the numerics start from given
// matrices, so they agree to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <Eigen/Dense>

#include "interpreter/analysis/bode.hpp"
#include "interpreter/analysis/complex_list.hpp"
#include "interpreter/analysis/poles.hpp"
#include "interpreter/analysis/time_response.hpp"
#include "interpreter/analysis/zeros.hpp"
#include "tests/interpreter/analysis/linear_systems.hpp"

namespace clyde::test {
namespace {

using interp::StateSpace;
using cd = std::complex<double>;

void expect_values(const std::vector<cd>& got, const std::vector<cd>& want, double tol = 1e-12) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i)
    EXPECT_LT(std::abs(got[i] - want[i]), tol * std::max(1.0, std::abs(want[i])))
        << i << ": " << got[i] << " vs " << want[i];
}

std::vector<cd> zeros_of(const StateSpace& s) {
  std::string why;
  auto z = interp::transmission_zeros(s, why);
  EXPECT_TRUE(z.has_value()) << why;
  return z ? *z : std::vector<cd>{};
}

TEST(Poles, AreTheEigenvaluesSortedByMagnitudeWithPairsTogether) {
  expect_values(interp::poles(mass_spring_damper().A), {{-1, 2}, {-1, -2}});
  expect_values(interp::poles(third_order_with_zero().A), {{-1, 0}, {-3, 0}, {-4, 0}}, 1e-11);
  expect_values(interp::poles(mimo_2x2().A), {{-1, 0}, {-2, 0}});
  EXPECT_TRUE(interp::poles(Eigen::MatrixXd(0, 0)).empty());
}

TEST(Zeros, AreTheFiniteEigenvaluesOfTheRosenbrockPencil) {
  EXPECT_TRUE(zeros_of(mass_spring_damper()).empty());  // relative degree 2: both at infinity
  expect_values(zeros_of(third_order_with_zero()), {{-2, 0}}, 1e-11);
  expect_values(zeros_of(mimo_2x2()), {{-3, 0}}, 1e-11);
  // (s - 1) / (s + 2) = 1 - 3 / (s + 2): a zero in the right half-plane, D != 0.
  StateSpace nmp{Eigen::MatrixXd::Constant(1, 1, -2), Eigen::MatrixXd::Constant(1, 1, 1),
                 Eigen::MatrixXd::Constant(1, 1, -3), Eigen::MatrixXd::Constant(1, 1, 1)};
  expect_values(zeros_of(nmp), {{1, 0}});
}

TEST(Zeros, NeedASquareRegularChannel) {
  StateSpace s = mimo_2x2();
  s.C = s.C.topRows(1).eval();
  s.D = s.D.topRows(1).eval();
  std::string why;
  EXPECT_FALSE(interp::transmission_zeros(s, why));
  EXPECT_NE(why.find("square"), std::string::npos) << why;
  // Both inputs act alike on one output... made square: y1 = y2 = x1, B's
  // columns equal: det G vanishes for every s.
  StateSpace singular = mimo_2x2();
  singular.B = (Eigen::MatrixXd(2, 2) << 1, 1, 0, 0).finished();
  singular.C = (Eigen::MatrixXd(2, 2) << 1, 0, 1, 0).finished();
  singular.D.setZero();
  EXPECT_FALSE(interp::transmission_zeros(singular, why));
  EXPECT_NE(why.find("every s"), std::string::npos) << why;
}

TEST(ComplexList, PrintsAPairOnOneLine) {
  std::vector<cd> v = {{-3, 0}, {-1, -2}, {-1, 2}, {0, 0}};
  interp::sort_by_magnitude(v);
  expect_values(v, {{0, 0}, {-1, 2}, {-1, -2}, {-3, 0}});
  EXPECT_EQ(interp::complex_lines(v, 8), (std::vector<std::string>{"0", "-1 ± 2 j", "-3"}));
  // The first two values: the pair is kept whole.
  EXPECT_EQ(interp::first_values(v, 2).size(), 3u);
  EXPECT_EQ(interp::first_values(v, 1).size(), 1u);
}

TEST(Bode, MassSpringDamperAtHandComputedPoints) {
  const interp::FrequencyResponse fr(mass_spring_damper());
  // G(j) = 1 / (4 + 2j) = 0.2 - 0.1j; G(j sqrt 5) = 1 / (2 sqrt 5 j).
  EXPECT_LT(std::abs(fr.at({0, 1})(0, 0) - cd(0.2, -0.1)), 1e-15);
  EXPECT_LT(std::abs(fr.at({0, std::sqrt(5.0)})(0, 0) - cd(0, -1 / (2 * std::sqrt(5.0)))), 1e-15);
  for (double w : interp::log_grid(0.01, 100, 41)) {
    const cd want = 1.0 / (cd(5 - w * w, 2 * w));
    EXPECT_LT(std::abs(fr.at({0, w})(0, 0) - want), 1e-14 * std::abs(want)) << w;
  }
}

TEST(Bode, ThirdOrderAndMimoAgreeWithTheirTransferFunctions) {
  const interp::FrequencyResponse third(third_order_with_zero()), mimo(mimo_2x2());
  for (double w : interp::log_grid(0.01, 1000, 31)) {
    const cd s(0, w);
    const cd g = (s + 2.0) / ((s + 1.0) * (s + 3.0) * (s + 4.0));
    EXPECT_LT(std::abs(third.at(s)(0, 0) - g), 1e-13 * std::abs(g)) << w;
    const Eigen::MatrixXcd G = mimo.at(s);
    EXPECT_LT(std::abs(G(0, 0) - 1.0 / (s + 1.0)), 1e-15);
    EXPECT_LT(std::abs(G(0, 1) - 1.0 / (s + 2.0)), 1e-15);
    EXPECT_EQ(G(1, 0), cd(0, 0));
    EXPECT_LT(std::abs(G(1, 1) - (1.0 / (s + 2.0) + 1.0)), 1e-15);
  }
}

TEST(Bode, TheHessenbergSolveEqualsAnLuSolve) {
  std::mt19937 gen(7);
  std::normal_distribution<double> normal;
  const int n = 40;
  StateSpace s{Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(gen); }),
               Eigen::MatrixXd::NullaryExpr(n, 2, [&] { return normal(gen); }),
               Eigen::MatrixXd::NullaryExpr(3, n, [&] { return normal(gen); }),
               Eigen::MatrixXd::NullaryExpr(3, 2, [&] { return normal(gen); })};
  const interp::FrequencyResponse fr(s);
  for (double w : {0.01, 0.7, 3.0, 50.0}) {
    const cd z(0, w);
    Eigen::MatrixXcd K = -s.A.cast<cd>();
    K.diagonal().array() += z;
    const Eigen::MatrixXcd want = s.C.cast<cd>() * K.partialPivLu().solve(s.B.cast<cd>()) + s.D.cast<cd>();
    EXPECT_LT((fr.at(z) - want).norm(), 1e-10 * want.norm()) << w;
  }
}

TEST(Bode, PhaseIsUnwrappedPastMinus180) {
  // 1 / (s + 1)^3: phase -3 atan(w), -252.9 degrees at w = 10.
  StateSpace s{(Eigen::MatrixXd(3, 3) << -1, 1, 0, 0, -1, 1, 0, 0, -1).finished(),
               (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished(),
               (Eigen::MatrixXd(1, 3) << 1, 0, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  const interp::FrequencyResponse fr(s);
  const std::vector<double> w = interp::log_grid(0.01, 100, 200);
  std::vector<cd> g;
  for (double x : w) g.push_back(fr.at({0, x})(0, 0));
  const std::vector<double> phase = interp::unwrapped_phase_degrees(g);
  for (size_t i = 0; i < w.size(); ++i)
    EXPECT_NEAR(phase[i], -3 * std::atan(w[i]) * 180 / std::numbers::pi, 1e-10) << w[i];
}

TEST(LogGrid, SpansTheEndsEvenlyInLog) {
  const std::vector<double> w = interp::log_grid(0.1, 100, 4);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], 0.1);
  EXPECT_NEAR(w[1], 1, 1e-14);
  EXPECT_NEAR(w[2], 10, 1e-13);
  EXPECT_EQ(w[3], 100);
}

TEST(TimeResponse, StepAndImpulseOfTheMassSpringDamperAreExactAtTheSamples) {
  const StateSpace s = mass_spring_damper();
  const interp::TimeResponse step = interp::step_response(s, 5), imp = interp::impulse_response(s, 5);
  ASSERT_EQ(step.t.size(), 1001u);
  EXPECT_EQ(step.t.back(), 5.0);
  for (size_t k = 0; k < step.t.size(); k += 37) {
    const double t = step.t[k];
    EXPECT_NEAR(step.y[k](0, 0), (1 - std::exp(-t) * (std::cos(2 * t) + 0.5 * std::sin(2 * t))) / 5, 1e-13) << t;
    EXPECT_NEAR(imp.y[k](0, 0), 0.5 * std::exp(-t) * std::sin(2 * t), 1e-13) << t;
  }
}

TEST(TimeResponse, ThirdOrderByPartialFractions) {
  const StateSpace s = third_order_with_zero();
  const interp::TimeResponse step = interp::step_response(s, 4), imp = interp::impulse_response(s, 4);
  for (size_t k = 0; k < step.t.size(); k += 53) {
    const double t = step.t[k], e1 = std::exp(-t), e3 = std::exp(-3 * t), e4 = std::exp(-4 * t);
    EXPECT_NEAR(step.y[k](0, 0), (1 - e1 - e3 + e4) / 6, 1e-13) << t;
    EXPECT_NEAR(imp.y[k](0, 0), e1 / 6 + e3 / 2 - 2 * e4 / 3, 1e-13) << t;
  }
}

TEST(TimeResponse, MimoChannelsSeparately) {
  const interp::TimeResponse step = interp::step_response(mimo_2x2(), 3);
  for (size_t k = 0; k < step.t.size(); k += 101) {
    const double t = step.t[k];
    const Eigen::MatrixXd& Y = step.y[k];
    EXPECT_NEAR(Y(0, 0), 1 - std::exp(-t), 1e-13);
    EXPECT_NEAR(Y(0, 1), (1 - std::exp(-2 * t)) / 2, 1e-13);
    EXPECT_EQ(Y(1, 0), 0);
    EXPECT_NEAR(Y(1, 1), (1 - std::exp(-2 * t)) / 2 + 1, 1e-13);
  }
}

}  // namespace
}  // namespace clyde::test
