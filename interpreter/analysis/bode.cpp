#include "interpreter/analysis/bode.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace clyde::interp {

namespace {

using RowMajorC = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Solves (s I - H) X = R for upper Hessenberg H: Gaussian elimination in
// which each column has one entry below the diagonal, so partial pivoting
// chooses between two rows and a step costs O(n) per row; then a triangular
// back substitution. O(n^2) in all (times the columns of R).
Eigen::MatrixXcd hessenberg_solve(const Eigen::MatrixXd& H, std::complex<double> s,
                                  Eigen::MatrixXcd R) {
  const Eigen::Index n = H.rows();
  RowMajorC W = (-H).cast<std::complex<double>>();
  W.diagonal().array() += s;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(W(k + 1, k)) > std::abs(W(k, k))) {
      W.row(k).tail(n - k).swap(W.row(k + 1).tail(n - k));
      R.row(k).swap(R.row(k + 1));
    }
    if (W(k + 1, k) == 0.0) continue;
    const std::complex<double> l = W(k + 1, k) / W(k, k);
    W.row(k + 1).tail(n - k) -= l * W.row(k).tail(n - k);
    R.row(k + 1) -= l * R.row(k);
  }
  W.triangularView<Eigen::Upper>().solveInPlace(R);
  return R;
}

}  // namespace

FrequencyResponse::FrequencyResponse(const StateSpace& sys) : D_(sys.D) {
  if (sys.A.rows() == 0) {
    QtB_ = sys.B;
    CQ_ = sys.C;
    return;
  }
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(sys.A);
  H_ = hess.matrixH();
  const Eigen::MatrixXd Q = hess.matrixQ();
  QtB_ = Q.transpose() * sys.B;
  CQ_ = sys.C * Q;
}

Eigen::MatrixXcd FrequencyResponse::at(std::complex<double> s) const {
  Eigen::MatrixXcd G = D_.cast<std::complex<double>>();
  if (H_.rows() == 0) return G;
  G += CQ_.cast<std::complex<double>>() * hessenberg_solve(H_, s, QtB_.cast<std::complex<double>>());
  return G;
}

std::vector<double> log_grid(double w0, double w1, int n) {
  std::vector<double> w(static_cast<size_t>(n));
  const double l0 = std::log10(w0), l1 = std::log10(w1);
  for (int i = 0; i < n; ++i) w[static_cast<size_t>(i)] = std::pow(10.0, l0 + (l1 - l0) * i / (n - 1));
  w.front() = w0;  // exactly the ends asked for
  w.back() = w1;
  return w;
}

std::vector<double> unwrapped_phase_degrees(const std::vector<std::complex<double>>& values) {
  std::vector<double> out;
  double previous = std::nan("");
  for (const std::complex<double>& g : values) {
    // An exact zero (a channel with no path from its input) has no phase.
    if (!std::isfinite(g.real()) || !std::isfinite(g.imag()) || g == 0.0) {
      out.push_back(std::nan(""));
      previous = std::nan("");
      continue;
    }
    double phase = std::arg(g) * 180 / std::numbers::pi;
    if (phase == -180) phase = 180;
    if (std::isfinite(previous)) phase -= 360 * std::round((phase - previous) / 360);
    out.push_back(phase);
    previous = phase;
  }
  return out;
}

}  // namespace clyde::interp
