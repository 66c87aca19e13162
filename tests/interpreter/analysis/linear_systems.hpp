// The three linear systems the analysis tests check against hand-computed
// answers (and tests/e2e/scipy_check.py against scipy.signal).
#pragma once

#include "interpreter/system/analytic_response.hpp"

namespace clyde::test {

// m x'' + c x' + k x = F with m = 1, c = 2, k = 5: G(s) = 1 / (s^2 + 2 s + 5),
// poles -1 +- 2j, no zeros.
inline interp::StateSpace mass_spring_damper() {
  interp::StateSpace s;
  s.A = (Eigen::MatrixXd(2, 2) << 0, 1, -5, -2).finished();
  s.B = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  s.C = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

// G(s) = (s + 2) / ((s + 1)(s + 3)(s + 4)) = (s + 2) / (s^3 + 8 s^2 + 19 s + 12),
// controllable canonical form.
inline interp::StateSpace third_order_with_zero() {
  interp::StateSpace s;
  s.A = (Eigen::MatrixXd(3, 3) << 0, 1, 0, 0, 0, 1, -12, -19, -8).finished();
  s.B = (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished();
  s.C = (Eigen::MatrixXd(1, 3) << 2, 1, 0).finished();
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

// A = diag(-1, -2), B = I, C = [1 1; 0 1], D = [0 0; 0 1]:
// G(s) = [1/(s+1), 1/(s+2); 0, 1/(s+2) + 1], det G = (s+3) / ((s+1)(s+2)),
// so one transmission zero at -3.
inline interp::StateSpace mimo_2x2() {
  interp::StateSpace s;
  s.A = (Eigen::MatrixXd(2, 2) << -1, 0, 0, -2).finished();
  s.B = Eigen::MatrixXd::Identity(2, 2);
  s.C = (Eigen::MatrixXd(2, 2) << 1, 1, 0, 1).finished();
  s.D = (Eigen::MatrixXd(2, 2) << 0, 0, 0, 1).finished();
  return s;
}

}  // namespace clyde::test
