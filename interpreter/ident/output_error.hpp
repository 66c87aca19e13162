// An output-error fit: the parameters p that minimise the sum of squares of
// a residual vector r(p) (simulated outputs minus measured ones) by
// Levenberg-Marquardt, with any parameter held at its value. r comes from a
// callback, so nothing here knows of models or simulations. So does the
// Jacobian when the caller has one (`jacobian`: the session's from CVODES
// forward sensitivities, run/sensitivity_run.hpp, for models that are
// continuous and smooth over the fit); otherwise it is by central
// differences of whole evaluations (each a re-simulation), the fallback for
// models whose events (sampled controllers, friction switches, sticking,
// resets) make jumps in the sensitivities that CVODES would not apply.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clyde::interp {

// r at the full parameter vector p (fixed ones at their values); false with
// `why` when it cannot be had (a simulation fails, p outside a range).
using Residuals = std::function<bool(const Eigen::VectorXd& p, Eigen::VectorXd& r, std::string& why)>;
// dr/dp at p, one column per parameter (fixed ones' columns are ignored);
// false with `why` when it cannot be had.
using ResidualJacobian = std::function<bool(const Eigen::VectorXd& p, Eigen::MatrixXd& J, std::string& why)>;

struct OutputErrorProblem {
  std::vector<std::string> names;
  Eigen::VectorXd start;    // every parameter; fixed ones at their values
  std::vector<bool> fixed;  // per parameter
  Residuals residuals;
  // When set, every Jacobian comes from it (a fresh one at every accepted
  // step: Broyden's updates are not used) instead of differences of
  // `residuals`.
  ResidualJacobian jacobian;
  // The difference step of parameter j: relative_step * max(|p_j|, |start_j|)
  // (relative_step itself when both are 0). Chosen by the caller well above
  // the evaluation's own noise (a solver's tolerance): the cube root of it
  // balances that noise against the central difference's O(h^2) error.
  double relative_step = 1e-3;
  int max_iterations = 100;
  // After an accepted step, update J by Broyden's rank-one formula instead
  // of differencing again (2 evaluations a free parameter saved a step);
  // the differences are taken again before a rejection or a convergence is
  // decided, so the standard errors always come from them.
  bool broyden = true;
  // Converged when a step (accepted or not) moves every parameter by at
  // most se_tolerance of its standard error (a change no data could tell), or changes the scaled parameters by at most
  // x_tolerance relative, or the sum of squares by at most f_tolerance
  // relative (both predicted and actual), or the residual is orthogonal to
  // every Jacobian column to within g_tolerance (the cosine).
  double se_tolerance = 1e-2;
  double x_tolerance = 1e-8;
  double f_tolerance = 1e-12;
  double g_tolerance = 1e-10;
};

struct OutputErrorFit {
  std::vector<std::string> names;
  std::vector<bool> fixed;
  Eigen::VectorXd theta;           // every parameter, fixed ones at their values
  // sqrt of the diagonal of sigma^2 (J^T J)^-1, sigma^2 = RSS / (N - p),
  // from the column-pivoting QR of the final Jacobian (0 when fixed).
  Eigen::VectorXd standard_error;
  Eigen::VectorXd residual;        // r at theta
  double rss = 0;                  // sum of r^2
  double rms_error = 0;            // sqrt(RSS / N)
  double start_rms_error = 0;      // at the start
  // Of the free parameters' columns of the final Jacobian: the largest
  // singular value over the smallest.
  double condition = 0;
  int samples = 0;                 // N, the length of r
  int free_parameters = 0;
  // Accepted steps; a Jacobian was evaluated before each, and the last one
  // (at the point one accepted step before the solution, or at it) gives
  // the standard errors and the condition number.
  int iterations = 0;
  int evaluations = 0;             // calls of residuals (simulations)
  int jacobian_evaluations = 0;    // calls of the problem's jacobian
  std::string converged;           // which test stopped it
};

// Fails (why says so) when the start cannot be evaluated, a Jacobian
// cannot be (a parameter whose steps both fail), fewer residuals than free
// parameters plus one are given, no free parameter is, the Jacobian's free
// columns are dependent at the solution, or no convergence within
// max_iterations.
std::optional<OutputErrorFit> fit_output_error(const OutputErrorProblem& problem, std::string& why);

}  // namespace clyde::interp
