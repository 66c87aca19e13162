// The output-error numerics on closed forms (no simulation): recovery of
// known parameters, fixed parameters held, a trial outside the parameters'
// range taken as a rejected step, the standard errors against the spread
// of many noisy fits, and the failures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "interpreter/ident/output_error.hpp"

namespace clyde::test {
namespace {

using interp::OutputErrorProblem;

// y(t) = A exp(-t/tau) + c at t = 0, 0.01, ..., 3: nonlinear in tau.
Eigen::VectorXd decay(const Eigen::VectorXd& p, int n) {
  Eigen::VectorXd y(n);
  for (int k = 0; k < n; ++k) y(k) = p(0) * std::exp(-0.01 * k / p(1)) + p(2);
  return y;
}

OutputErrorProblem decay_problem(const Eigen::VectorXd& data, Eigen::VectorXd start) {
  OutputErrorProblem pr;
  pr.names = {"A", "tau", "c"};
  pr.start = std::move(start);
  pr.fixed = {false, false, false};
  const int n = static_cast<int>(data.size());
  pr.residuals = [data, n](const Eigen::VectorXd& p, Eigen::VectorXd& r, std::string& why) {
    if (!(p(1) > 0)) {
      why = "tau must be > 0";
      return false;
    }
    r = decay(p, n) - data;
    return true;
  };
  pr.relative_step = 1e-5;
  return pr;
}

TEST(OutputError, RecoversKnownParametersFromExactData) {
  const Eigen::Vector3d truth(2, 0.7, -0.5);
  const Eigen::VectorXd data = decay(truth, 301);
  std::string why;
  auto fit = interp::fit_output_error(decay_problem(data, Eigen::Vector3d(1, 2, 0)), why);
  ASSERT_TRUE(fit) << why;
  EXPECT_LT((fit->theta - truth).cwiseAbs().maxCoeff(), 1e-9) << fit->theta.transpose();
  EXPECT_LT(fit->rms_error, 1e-9);
  EXPECT_GT(fit->start_rms_error, 0.1);
  EXPECT_EQ(fit->samples, 301);
  EXPECT_EQ(fit->free_parameters, 3);
  // The start, a Jacobian (2 evaluations a free parameter), a trial at least.
  EXPECT_GE(fit->evaluations, 1 + 7);
  EXPECT_GT(fit->condition, 1);
  EXPECT_FALSE(fit->converged.empty());
}

// Broyden's updates between differenced Jacobians save evaluations and
// reach the same point, with the same standard errors (both from
// differences at the end).
TEST(OutputError, BroydenUpdatesReachTheSamePointCheaper) {
  const Eigen::Vector3d truth(2, 0.7, -0.5);
  Eigen::VectorXd data = decay(truth, 301);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.02);
  for (Eigen::Index k = 0; k < data.size(); ++k) data(k) += noise(rng);
  OutputErrorProblem pr = decay_problem(data, Eigen::Vector3d(1, 2, 0));
  std::string why;
  auto updated = interp::fit_output_error(pr, why);
  ASSERT_TRUE(updated) << why;
  pr.broyden = false;
  auto differenced = interp::fit_output_error(pr, why);
  ASSERT_TRUE(differenced) << why;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(updated->theta(j), differenced->theta(j), 0.01 * differenced->standard_error(j)) << j;
    EXPECT_NEAR(updated->standard_error(j), differenced->standard_error(j), 1e-3 * differenced->standard_error(j));
  }
  EXPECT_LT(updated->evaluations, differenced->evaluations);
}

TEST(OutputError, HoldsFixedParameters) {
  const Eigen::Vector3d truth(2, 0.7, -0.5);
  const Eigen::VectorXd data = decay(truth, 301);
  OutputErrorProblem pr = decay_problem(data, Eigen::Vector3d(1, 2, -0.5));
  pr.fixed = {false, false, true};
  std::string why;
  auto fit = interp::fit_output_error(pr, why);
  ASSERT_TRUE(fit) << why;
  EXPECT_EQ(fit->theta(2), -0.5);
  EXPECT_EQ(fit->standard_error(2), 0);
  EXPECT_EQ(fit->free_parameters, 2);
  EXPECT_LT((fit->theta - truth).cwiseAbs().maxCoeff(), 1e-9);
  // Held at a wrong value: the others absorb what they can, and c stays.
  pr.start(2) = -0.4;
  fit = interp::fit_output_error(pr, why);
  ASSERT_TRUE(fit) << why;
  EXPECT_EQ(fit->theta(2), -0.4);
  EXPECT_GT(fit->rms_error, 1e-3);
}

// A start far off makes Gauss-Newton propose tau < 0; the callback refuses
// it and the fit shortens its step instead of failing.
TEST(OutputError, ARefusedTrialIsARejectedStep) {
  const Eigen::Vector3d truth(2, 0.05, 0);
  const Eigen::VectorXd data = decay(truth, 301);
  int refused = 0;
  OutputErrorProblem pr = decay_problem(data, Eigen::Vector3d(1, 1.5, 0.5));
  auto inner = pr.residuals;
  pr.residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, std::string& why) {
    const bool ok = inner(p, r, why);
    refused += ok ? 0 : 1;
    return ok;
  };
  std::string why;
  auto fit = interp::fit_output_error(pr, why);
  ASSERT_TRUE(fit) << why;
  EXPECT_LT((fit->theta - truth).cwiseAbs().maxCoeff(), 1e-8) << fit->theta.transpose();
  EXPECT_GT(refused, 0);
}

// White noise of known sigma: the reported 95 % intervals hold the truth
// in about 95 % of 200 seeded data sets, and sigma comes back.
TEST(OutputError, StandardErrorsMatchTheSpreadOfNoisyFits) {
  const Eigen::Vector3d truth(2, 0.7, -0.5);
  const Eigen::VectorXd clean = decay(truth, 301);
  std::mt19937 rng(20261224);
  std::normal_distribution<double> noise(0, 0.02);
  const int sets = 200;
  int inside[3] = {0, 0, 0};
  for (int s = 0; s < sets; ++s) {
    Eigen::VectorXd data = clean;
    for (Eigen::Index k = 0; k < data.size(); ++k) data(k) += noise(rng);
    std::string why;
    auto fit = interp::fit_output_error(decay_problem(data, Eigen::Vector3d(1.5, 1, 0)), why);
    ASSERT_TRUE(fit) << why;
    EXPECT_NEAR(fit->rms_error, 0.02, 0.004);
    for (int j = 0; j < 3; ++j) inside[j] += std::abs(fit->theta(j) - truth(j)) <= 1.96 * fit->standard_error(j);
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_GE(inside[j], 0.90 * sets) << j;
    EXPECT_LE(inside[j], 0.99 * sets) << j;
  }
}

TEST(OutputError, Failures) {
  const Eigen::VectorXd data = decay(Eigen::Vector3d(2, 0.7, -0.5), 301);
  std::string why;
  OutputErrorProblem pr = decay_problem(data, Eigen::Vector3d(1, -1, 0));
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "at the start: tau must be > 0");
  pr = decay_problem(data, Eigen::Vector3d(1, 1, 0));
  pr.fixed = {true, true, true};
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "no parameter is free");
  // A and c are the same direction when tau is huge and the data span a
  // tiny part of it... exactly so for a parameter that does nothing.
  pr = decay_problem(data, Eigen::Vector3d(1, 1, 0));
  pr.names.push_back("unused");
  pr.start = Eigen::Vector4d(1, 1, 0, 3);
  pr.fixed.push_back(false);
  auto inner = pr.residuals;
  pr.residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, std::string& w) {
    return inner(p.head(3), r, w);
  };
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "'unused' does not change the outputs: fix it or use richer data");
  pr = decay_problem(data.head(3), Eigen::Vector3d(1, 1, 0));
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why, "3 residuals cannot determine 3 free parameters (at least 4 are needed)");
  pr = decay_problem(data, Eigen::Vector3d(1, 2, 0));
  pr.max_iterations = 1;
  EXPECT_FALSE(interp::fit_output_error(pr, why));
  EXPECT_EQ(why.substr(0, 31), "no convergence in 1 iteration (");
}

}  // namespace
}  // namespace clyde::test
