#include "interpreter/analysis/time_response.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace clyde::interp {

ZeroOrderHold zero_order_hold(const StateSpace& sys, double h) {
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = sys.A * h;
  M.topRightCorner(n, m) = sys.B * h;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

namespace {

TimeResponse respond(const StateSpace& sys, double t1, int intervals, bool impulse) {
  const double h = t1 / intervals;
  const ZeroOrderHold d = zero_order_hold(sys, h);
  TimeResponse r;
  r.t.reserve(static_cast<size_t>(intervals) + 1);
  r.y.reserve(static_cast<size_t>(intervals) + 1);
  Eigen::MatrixXd X = impulse ? sys.B : Eigen::MatrixXd::Zero(sys.A.rows(), sys.B.cols());
  for (int k = 0; k <= intervals; ++k) {
    r.t.push_back(k == intervals ? t1 : k * h);
    r.y.push_back(sys.C * X + (impulse ? Eigen::MatrixXd::Zero(sys.D.rows(), sys.D.cols()) : sys.D));
    X = d.Ad * X;
    if (!impulse) X += d.Bd;
  }
  return r;
}

}  // namespace

TimeResponse step_response(const StateSpace& sys, double t1, int intervals) {
  return respond(sys, t1, intervals, false);
}

TimeResponse impulse_response(const StateSpace& sys, double t1, int intervals) {
  return respond(sys, t1, intervals, true);
}

}  // namespace clyde::interp
