// A linear-in-parameters fit phi = X theta by Eigen's column-pivoting QR of
// X (never the normal equations, whose condition is that of X squared),
// with any parameter fixed at a value (its column moved to the left-hand
// side), standard errors from the same factor and the condition number of
// the regressor matrix.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clyde::interp {

struct Regression {
  std::vector<std::string> names;         // one a column of X
  Eigen::VectorXd phi;                    // N
  Eigen::MatrixXd X;                      // N x names.size()
  std::vector<std::optional<double>> fixed;  // per parameter: its value, or free
  // Over how many samples the equation errors may be correlated: filtered
  // data's are (noise through 1/C stays correlated for a few 1/W). 0: white.
  int correlation_samples = 0;
};

struct LeastSquaresFit {
  std::vector<std::string> names;
  std::vector<bool> fixed;
  Eigen::VectorXd theta;           // every parameter, fixed ones at their values
  // sigma^2 (R^T R)^-1's diagonal, rooted (0 when fixed): right for white
  // equation errors, and too small for filtered ones, whose correlation it
  // ignores.
  Eigen::VectorXd white_standard_error;
  // Allowing for errors correlated over Regression::correlation_samples:
  // R^-1 Q^T S Q R^-T with S the residuals' autocovariance up to that lag,
  // tapered by Bartlett's window (Newey-West); white_standard_error when 0.
  Eigen::VectorXd standard_error;
  Eigen::VectorXd phi_hat;         // X theta
  double rms_residual = 0;         // sqrt(sum (phi - phi_hat)^2 / N)
  // Of the free parameters' columns of X: the largest singular value over
  // the smallest (those of R, which has X's).
  double condition = 0;
  int samples = 0;
  int free_parameters = 0;
  int correlation_samples = 0;  // as Regression's, at most samples - 1
};

// Fails (why says which parameters) when fewer samples than free
// parameters plus one are given, when a column is not finite, or when the
// free columns are dependent (rank below their number, as the QR's
// threshold judges): then fixing one of the named parameters is the way out.
std::optional<LeastSquaresFit> fit_least_squares(const Regression& r, std::string& why);

}  // namespace clyde::interp
