#include "interpreter/ident/state_variable_filter.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "interpreter/analysis/time_response.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

namespace {

// One interval of length h: x+ = Ad x + B0 v_k + B1 (v_k+1 - v_k). The
// zero-order hold is the analysis room's (B1 = 0); the linear hold reads
// B0 and B1 off the exponential of [A h, B h, 0; 0, 0, 1; 0, 0, 0] (Van
// Loan): B0 = int_0^h e^{A r} dr B, B1 = int_0^h e^{A r} (h - r)/h dr B.
struct Step {
  Eigen::Matrix2d Ad;
  Eigen::Vector2d B0, B1;
};

Step discretise(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, double h, Hold hold) {
  Step s;
  if (hold == Hold::Zero) {
    StateSpace ss{A, B, Eigen::MatrixXd::Zero(1, 2), Eigen::MatrixXd::Zero(1, 1)};
    const ZeroOrderHold d = zero_order_hold(ss, h);
    s.Ad = d.Ad;
    s.B0 = d.Bd;
    s.B1.setZero();
    return s;
  }
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() = A * h;
  M.block<2, 1>(0, 2) = B * h;
  M(2, 3) = 1;
  const Eigen::Matrix4d E = M.exp();
  s.Ad = E.topLeftCorner<2, 2>();
  s.B0 = E.block<2, 1>(0, 2);
  s.B1 = E.block<2, 1>(0, 3);
  return s;
}

}  // namespace

const char* hold_name(Hold h) { return h == Hold::Zero ? "zero-order hold" : "linear hold"; }

StateVariableFilter::StateVariableFilter(double bandwidth) : w_(bandwidth) {
  A_ << 0, 1, -w_ * w_, -2 * w_;
  B_ << 0, 1;
}

std::string StateVariableFilter::description() const {
  return "1/(1 + s/" + format_number(w_) + ")^2";
}

FilteredSignal StateVariableFilter::run(const std::vector<double>& t, const std::vector<double>& v,
                                        Hold hold) const {
  const size_t n = t.size();
  FilteredSignal out;
  out.f0.resize(n);
  out.f1.resize(n);
  out.f2.resize(n);
  const double w2 = w_ * w_;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  // Uniformly sampled data needs one exponential; a run with events a few.
  // Sample times k dt differ from each other's spacing by rounding: an
  // interval within 1e-10 of the last one's reuses its matrices (a state
  // error of 1e-10 relative, far below the data's).
  double h_step = -1;
  Step step;
  for (size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const double h = t[k] - t[k - 1];
      if (h > 0) {
        if (std::abs(h - h_step) > 1e-10 * h) {
          step = discretise(A_, B_, h, hold);
          h_step = h;
        }
        x = step.Ad * x + step.B0 * v[k - 1] + step.B1 * (v[k] - v[k - 1]);
      }
    }
    // C(s) = (s^2 + 2 W s + W^2) / W^2: the outputs are W^2 x1, W^2 x2 and
    // W^2 x2' = W^2 (v - 2 W x2 - W^2 x1).
    out.f0[k] = w2 * x(0);
    out.f1[k] = w2 * x(1);
    out.f2[k] = w2 * (v[k] - 2 * w_ * x(1) - w2 * x(0));
  }
  return out;
}

}  // namespace clyde::interp
