// The state-variable filter of least-squares identification (thesis eqs.
// 6-2..6-5): a sampled signal v passed exactly through 1/C(s), s/C(s) and
// s^2/C(s) with C(s) = (1 + s/W)^2, a double pole at -W and unit gain at
// s = 0, W the bandwidth the user sets. The filter is the continuous one,
// integrated over each sample interval by the matrix exponential for the
// data's hold, not a difference formula: with the zero-order hold (v
// constant over [t_k, t_k+1)) the outputs are exact at the samples for a
// piecewise-constant v; with the linear hold (v interpolated linearly),
// for a piecewise-linear v.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace clyde::interp {

enum class Hold { Zero, Linear };

const char* hold_name(Hold h);  // "zero-order hold", "linear hold"

// At every sample t_k: (1/C) v, (s/C) v and (s^2/C) v, the filter starting
// at rest at t_0.
struct FilteredSignal {
  std::vector<double> f0, f1, f2;
};

class StateVariableFilter {
 public:
  explicit StateVariableFilter(double bandwidth);

  double bandwidth() const { return w_; }
  // "1/(1 + s/20)^2"
  std::string description() const;

  // t non-decreasing (an interval of length 0, a run's event, leaves the
  // state as it is), v of the same length.
  FilteredSignal run(const std::vector<double>& t, const std::vector<double>& v, Hold hold) const;

 private:
  double w_;
  // x1 = v / (s^2 + 2 W s + W^2), x2 = x1': x' = A x + B v.
  Eigen::Matrix2d A_;
  Eigen::Vector2d B_;
};

}  // namespace clyde::interp
