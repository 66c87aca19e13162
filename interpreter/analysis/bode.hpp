// The frequency response G(j omega) = C (j omega I - A)^-1 B + D of a linear
// model on many frequencies: A is reduced to Hessenberg form once
// (A = Q H Q^T), and each frequency costs one O(n^2) elimination of the
// Hessenberg matrix j omega I - H instead of a fresh O(n^3) LU.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "interpreter/system/analytic_response.hpp"

namespace clyde::interp {

class FrequencyResponse {
 public:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // The elimination's matrices, as real and imaginary parts, reused from
  // one frequency to the next.
  struct Workspace {
    RowMajor Wr, Wi, Rr, Ri;
    Eigen::MatrixXd Xr, Xi;
  };

  explicit FrequencyResponse(const StateSpace& sys);
  // G(s), outputs x inputs; an s at a pole gives non-finite entries.
  Eigen::MatrixXcd at(std::complex<double> s) const;
  Eigen::MatrixXcd at(std::complex<double> s, Workspace& w) const;
  // G(j omega) for each omega.
  std::vector<Eigen::MatrixXcd> along(const std::vector<double>& omega) const;

 private:
  RowMajor H_;           // Q^T A Q, upper Hessenberg
  Eigen::MatrixXd QtB_;  // Q^T B
  Eigen::MatrixXd CQ_;   // C Q
  Eigen::MatrixXd D_;
};

// n frequencies from w0 to w1 (0 < w0 < w1, n >= 2), evenly spaced in log.
std::vector<double> log_grid(double w0, double w1, int n);

// The phase of each value in degrees, continued across the +-180 degree
// cut (each step changed by the multiple of 360 that makes it smallest),
// starting in (-180, 180]. Non-finite values and exact zeros give NaN and
// restart the continuation after them.
std::vector<double> unwrapped_phase_degrees(const std::vector<std::complex<double>>& values);

}  // namespace clyde::interp
