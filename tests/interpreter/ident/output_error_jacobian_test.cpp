// The output-error numerics with the caller's Jacobian (what ident oe's
// sensitivities give): the same solution as by differences, a fresh
// Jacobian at every accepted step and no residual spent on differences,
// fixed parameters' columns ignored, and a Jacobian that cannot be had or
// has the wrong shape reported.
#include <gtest/gtest.h>

#include <cmath>

#include "interpreter/ident/output_error.hpp"

namespace clyde::test {
namespace {

using interp::OutputErrorProblem;

constexpr int kPoints = 301;

// y(t) = A exp(-t/tau) + c at t = 0, 0.01, ..., 3, and its exact Jacobian.
Eigen::VectorXd decay(const Eigen::VectorXd& p) {
  Eigen::VectorXd y(kPoints);
  for (int k = 0; k < kPoints; ++k) y(k) = p(0) * std::exp(-0.01 * k / p(1)) + p(2);
  return y;
}
Eigen::MatrixXd decay_jacobian(const Eigen::VectorXd& p) {
  Eigen::MatrixXd J(kPoints, 3);
  for (int k = 0; k < kPoints; ++k) {
    const double t = 0.01 * k, e = std::exp(-t / p(1));
    J(k, 0) = e;
    J(k, 1) = p(0) * e * t / (p(1) * p(1));
    J(k, 2) = 1;
  }
  return J;
}

OutputErrorProblem problem(const Eigen::VectorXd& data, bool exact) {
  OutputErrorProblem pr;
  pr.names = {"A", "tau", "c"};
  pr.start = Eigen::Vector3d(1, 2, 0);
  pr.fixed = {false, false, false};
  pr.residuals = [data](const Eigen::VectorXd& p, Eigen::VectorXd& r, std::string&) {
    r = decay(p) - data;
    return true;
  };
  if (exact)
    pr.jacobian = [](const Eigen::VectorXd& p, Eigen::MatrixXd& J, std::string&) {
      J = decay_jacobian(p);
      return true;
    };
  pr.relative_step = 1e-5;
  return pr;
}

// A deterministic, noise-like wiggle: a minimum with a non-zero residual.
Eigen::VectorXd data() {
  Eigen::VectorXd d = decay(Eigen::Vector3d(2, 0.7, -0.5));
  for (int k = 0; k < kPoints; ++k) d(k) += 0.01 * std::sin(37.0 * k);
  return d;
}

TEST(OutputErrorJacobian, TheSameSolutionAsByDifferences) {
  std::string why;
  const auto exact = interp::fit_output_error(problem(data(), true), why);
  ASSERT_TRUE(exact) << why;
  const auto diff = interp::fit_output_error(problem(data(), false), why);
  ASSERT_TRUE(diff) << why;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(exact->theta(j), diff->theta(j), 1e-3 * exact->standard_error(j)) << j;
    EXPECT_NEAR(exact->standard_error(j), diff->standard_error(j), 1e-4 * exact->standard_error(j)) << j;
  }
  // One Jacobian before each accepted step and one at the end at most;
  // the residuals only for the start and the trials.
  EXPECT_EQ(diff->jacobian_evaluations, 0);
  EXPECT_GE(exact->jacobian_evaluations, exact->iterations);
  EXPECT_LE(exact->jacobian_evaluations, exact->iterations + 1);
  EXPECT_LE(exact->evaluations, exact->iterations * 4 + 1);
  EXPECT_LT(exact->evaluations, diff->evaluations);
}

TEST(OutputErrorJacobian, AFixedParametersColumnIsIgnored) {
  OutputErrorProblem pr = problem(data(), true);
  pr.fixed = {false, false, true};
  pr.start(2) = -0.5;
  std::string why;
  const auto fit = interp::fit_output_error(pr, why);
  ASSERT_TRUE(fit) << why;
  EXPECT_EQ(fit->theta(2), -0.5);
  EXPECT_EQ(fit->standard_error(2), 0);
  EXPECT_EQ(fit->free_parameters, 2);
}

TEST(OutputErrorJacobian, FailuresAreReported) {
  OutputErrorProblem pr = problem(data(), true);
  pr.jacobian = [](const Eigen::VectorXd&, Eigen::MatrixXd&, std::string& why) {
    why = "the solver stopped";
    return false;
  };
  std::string why;
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "the Jacobian cannot be had: the solver stopped");
  pr.jacobian = [](const Eigen::VectorXd&, Eigen::MatrixXd& J, std::string&) {
    J = Eigen::MatrixXd::Zero(3, 3);
    return true;
  };
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "the Jacobian has 3 x 3 entries, not 301 x 3");
}

}  // namespace
}  // namespace clyde::test
