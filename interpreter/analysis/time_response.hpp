// The step and impulse responses of a linear model, exact at the sample
// points: over one sample interval h the state moves by the matrix
// exponential, x(t + h) = e^{A h} x(t) + (integral_0^h e^{A r} dr) B u for an
// input held constant (zero-order hold), both read off the exponential of
// the augmented matrix [A B; 0 0] h (Van Loan).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "interpreter/system/analytic_response.hpp"

namespace clyde::interp {

struct TimeResponse {
  std::vector<double> t;
  // Per sample, outputs x inputs: output i for a unit step (or impulse) in
  // input j alone, the state starting at zero.
  std::vector<Eigen::MatrixXd> y;
};

// x' = A x + B u over one interval h with u held constant, exactly:
// x(t + h) = Ad x(t) + Bd u(t) (what the responses below step by, and what
// ident's state-variable filters run on sampled data).
struct ZeroOrderHold {
  Eigen::MatrixXd Ad, Bd;
};
ZeroOrderHold zero_order_hold(const StateSpace& sys, double h);

// Samples at 0, h, ..., t1 with h = t1 / intervals (intervals = 1000, as
// simu's default store interval).
TimeResponse step_response(const StateSpace& sys, double t1, int intervals = 1000);
// The response to a unit impulse at t = 0 (the state jumps to B), without
// the impulse D delta(t) itself, which no sample can hold.
TimeResponse impulse_response(const StateSpace& sys, double t1, int intervals = 1000);

}  // namespace clyde::interp
