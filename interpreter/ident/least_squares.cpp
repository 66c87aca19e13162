#include "interpreter/ident/least_squares.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

std::optional<LeastSquaresFit> fit_least_squares(const Regression& r, std::string& why) {
  const Eigen::Index n = r.X.rows();
  const size_t p = r.names.size();
  LeastSquaresFit fit;
  fit.names = r.names;
  fit.samples = static_cast<int>(n);
  fit.theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p));
  fit.standard_error = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p));
  // The fixed parameters' part of X theta moves to the left-hand side.
  Eigen::VectorXd lhs = r.phi;
  std::vector<Eigen::Index> free;
  for (size_t j = 0; j < p; ++j) {
    const Eigen::Index c = static_cast<Eigen::Index>(j);
    fit.fixed.push_back(r.fixed[j].has_value());
    if (r.fixed[j]) {
      fit.theta(c) = *r.fixed[j];
      if (*r.fixed[j] != 0) lhs -= *r.fixed[j] * r.X.col(c);
    } else {
      free.push_back(c);
    }
  }
  const Eigen::Index q = static_cast<Eigen::Index>(free.size());
  fit.free_parameters = static_cast<int>(q);
  if (q == 0) {
    why = "every parameter is fixed: nothing to estimate";
    return std::nullopt;
  }
  if (n < q + 1) {
    why = count_text(n, "sample") + " are too few for " + count_text(q, "free parameter") + " (at least " +
          std::to_string(q + 1) + " are needed)";
    return std::nullopt;
  }
  Eigen::MatrixXd Xf(n, q);
  for (Eigen::Index j = 0; j < q; ++j) Xf.col(j) = r.X.col(free[static_cast<size_t>(j)]);
  if (!Xf.allFinite() || !lhs.allFinite()) {
    why = "the filtered data are not all finite (a signal holds NaN or infinity)";
    return std::nullopt;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xf);
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(q, q).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  fit.condition = sv(q - 1) > 0 ? sv(0) / sv(q - 1) : INFINITY;
  if (qr.rank() < q) {
    // The columns pivoted last are the ones the others already explain.
    std::string dependent;
    for (Eigen::Index k = qr.rank(); k < q; ++k)
      dependent += (dependent.empty() ? "" : ", ") + r.names[static_cast<size_t>(free[static_cast<size_t>(qr.colsPermutation().indices()(k))])];
    why = "the regressors are linearly dependent (rank " + std::to_string(qr.rank()) + " of " +
          std::to_string(q) + ", condition number " + format_number(fit.condition, 3) +
          "): the data do not determine " + dependent + "; fix it (fix NAME) or use richer data";
    return std::nullopt;
  }
  const Eigen::VectorXd z = qr.solve(lhs);
  for (Eigen::Index j = 0; j < q; ++j) fit.theta(free[static_cast<size_t>(j)]) = z(j);
  fit.phi_hat = r.X * fit.theta;
  const double rss = (r.phi - fit.phi_hat).squaredNorm();
  fit.rms_residual = std::sqrt(rss / static_cast<double>(n));
  // cov(z) = sigma^2 (Xf^T Xf)^-1 = sigma^2 P (R^T R)^-1 P^T with
  // Xf P = Q R: the rows of R^-1 give the diagonal without forming X^T X.
  const double sigma2 = rss / static_cast<double>(n - q);
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(q, q));
  fit.white_standard_error = fit.standard_error;
  for (Eigen::Index k = 0; k < q; ++k) {
    const Eigen::Index j = qr.colsPermutation().indices()(k);
    fit.white_standard_error(free[static_cast<size_t>(j)]) = std::sqrt(sigma2 * Rinv.row(k).squaredNorm());
  }
  fit.standard_error = fit.white_standard_error;
  const Eigen::Index lags = std::min<Eigen::Index>(r.correlation_samples, n - 1);
  fit.correlation_samples = static_cast<int>(lags);
  if (lags > 0) {
    // z - z_true = R^-1 Q1^T e (Q1 = Xf P R^-1, N x q): its covariance is
    // R^-1 (sum_k,l v_k v_l^T) R^-T with v_k = q_k e_k, the inner sum over
    // |k - l| <= lags with Bartlett's weights 1 - |k - l|/(lags + 1)
    // (positive semi-definite, unlike a cut). Those weights count the
    // windows of lags + 1 samples that hold both k and l, so the sum is
    // that of B B^T over every window's sum B of v, divided by lags + 1:
    // O(N q^2), not O(N lags q^2).
    Eigen::MatrixXd V(n, q);  // Q1: Xf's columns in pivot order, times R^-1
    for (Eigen::Index k = 0; k < q; ++k) V.col(k) = Xf.col(qr.colsPermutation().indices()(k));
    R.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(V);
    V.array().colwise() *= (lhs - Xf * z).array();
    // The window sums from the running sums of V (row i: v_0 + ... + v_i-1),
    // one row a window, then one product.
    Eigen::MatrixXd cumulative(n + 1, q);
    cumulative.row(0).setZero();
    for (Eigen::Index i = 0; i < n; ++i) cumulative.row(i + 1) = cumulative.row(i) + V.row(i);
    Eigen::MatrixXd windows(n + lags, q);
    for (Eigen::Index m = -lags; m < n; ++m)
      windows.row(m + lags) = cumulative.row(std::min(m + lags, n - 1) + 1) - cumulative.row(std::max<Eigen::Index>(m, 0));
    Eigen::MatrixXd S = windows.transpose() * windows;
    S /= static_cast<double>(lags + 1);
    // Degrees of freedom as for sigma^2.
    S *= static_cast<double>(n) / static_cast<double>(n - q);
    const Eigen::MatrixXd C = Rinv * S * Rinv.transpose();
    for (Eigen::Index k = 0; k < q; ++k) {
      const Eigen::Index j = qr.colsPermutation().indices()(k);
      fit.standard_error(free[static_cast<size_t>(j)]) = std::sqrt(std::max(0.0, C(k, k)));
    }
  }
  return fit;
}

}  // namespace clyde::interp
