#include "interpreter/analysis/bode.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace clyde::interp {

namespace {

// Solves (s I - H) X = R for upper Hessenberg H: Gaussian elimination in
// which each column has one entry below the diagonal, so partial pivoting
// chooses between two rows and a step costs O(n) per row; then a triangular
// back substitution. O(n^2) in all (times the columns of R). The complex
// matrix is kept as its real and imaginary parts, so that each row
// operation is a few real vector operations (twice the throughput of
// complex ones where the vector unit holds two doubles).
Eigen::MatrixXcd hessenberg_solve(const FrequencyResponse::RowMajor& H, std::complex<double> s,
                                  const Eigen::MatrixXd& R0, FrequencyResponse::Workspace& w) {
  const Eigen::Index n = H.rows(), m = R0.cols();
  // Into buffers kept between frequencies: a fresh matrix of this size
  // would be a fresh mapping of pages each time.
  FrequencyResponse::RowMajor &Wr = w.Wr, &Wi = w.Wi, &Rr = w.Rr, &Ri = w.Ri;
  Wr = -H;
  Wi.setZero(n, n);
  Wr.diagonal().array() += s.real();
  Wi.diagonal().array() += s.imag();
  Rr = R0;
  Ri.setZero(n, m);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const Eigen::Index len = n - k;
    const std::complex<double> pivot(Wr(k, k), Wi(k, k)), below(Wr(k + 1, k), Wi(k + 1, k));
    if (std::abs(below) > std::abs(pivot)) {
      Wr.row(k).tail(len).swap(Wr.row(k + 1).tail(len));
      Wi.row(k).tail(len).swap(Wi.row(k + 1).tail(len));
      Rr.row(k).swap(Rr.row(k + 1));
      Ri.row(k).swap(Ri.row(k + 1));
    }
    if (below == 0.0) continue;
    const std::complex<double> l = std::complex<double>(Wr(k + 1, k), Wi(k + 1, k)) /
                                   std::complex<double>(Wr(k, k), Wi(k, k));
    const double lr = l.real(), li = l.imag();
    Wr.row(k + 1).tail(len) -= lr * Wr.row(k).tail(len) - li * Wi.row(k).tail(len);
    Wi.row(k + 1).tail(len) -= lr * Wi.row(k).tail(len) + li * Wr.row(k).tail(len);
    Rr.row(k + 1) -= lr * Rr.row(k) - li * Ri.row(k);
    Ri.row(k + 1) -= lr * Ri.row(k) + li * Rr.row(k);
  }
  // Back substitution, row by row from the last.
  Eigen::MatrixXd &Xr = w.Xr, &Xi = w.Xi;
  Xr.resize(n, m);
  Xi.resize(n, m);
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const Eigen::Index len = n - i - 1;
    const std::complex<double> d(Wr(i, i), Wi(i, i));
    for (Eigen::Index j = 0; j < m; ++j) {
      double xr = Rr(i, j), xi = Ri(i, j);
      if (len > 0) {
        const auto wr = Wr.row(i).tail(len), wi = Wi.row(i).tail(len);
        const auto yr = Xr.col(j).tail(len), yi = Xi.col(j).tail(len);
        xr -= wr.dot(yr) - wi.dot(yi);
        xi -= wr.dot(yi) + wi.dot(yr);
      }
      const std::complex<double> x = std::complex<double>(xr, xi) / d;
      Xr(i, j) = x.real();
      Xi(i, j) = x.imag();
    }
  }
  Eigen::MatrixXcd X(n, m);
  X.real() = Xr;
  X.imag() = Xi;
  return X;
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
  // Q applied as its Householder reflections, never formed (O(n^2) a column).
  QtB_ = hess.matrixQ().transpose() * sys.B;
  CQ_ = (hess.matrixQ().transpose() * sys.C.transpose()).transpose();
}

Eigen::MatrixXcd FrequencyResponse::at(std::complex<double> s, Workspace& w) const {
  Eigen::MatrixXcd G = D_.cast<std::complex<double>>();
  if (H_.rows() == 0) return G;
  G += CQ_.cast<std::complex<double>>() * hessenberg_solve(H_, s, QtB_, w);
  return G;
}

Eigen::MatrixXcd FrequencyResponse::at(std::complex<double> s) const {
  Workspace w;
  return at(s, w);
}

std::vector<Eigen::MatrixXcd> FrequencyResponse::along(const std::vector<double>& omega) const {
  Workspace w;
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(omega.size());
  for (double x : omega) out.push_back(at({0.0, x}, w));
  return out;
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
