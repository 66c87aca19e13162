#include "interpreter/ident/dcmotor_structure.hpp"

#include <algorithm>
#include <cmath>

namespace clyde::interp {

namespace {
// How many filter time constants 1/W the equation errors are taken to be
// correlated over.
constexpr double kCorrelationTimes = 10;
}  // namespace

const std::vector<std::string>& dcmotor_parameters() {
  static const std::vector<std::string> names = {"a0", "a1", "a2", "f1", "f2"};
  return names;
}

void friction_indicators(const MotorData& d, Hold input_hold, std::vector<double>& forwards,
                         std::vector<double>& backwards) {
  const size_t n = d.t.size();
  forwards.assign(n, 0.0);
  backwards.assign(n, 0.0);
  for (size_t k = 0; k < n; ++k) {
    double w;
    if (!d.speed.empty())
      w = d.speed[k];
    else if (n < 2)
      w = 0;
    else
      w = d.y[std::min(k + 1, n - 1)] -
          d.y[input_hold == Hold::Zero || k == 0 ? std::min(k, n - 2) : k - 1];
    if (w > 0) forwards[k] = 1;   // sign(w + |w|)
    if (w < 0) backwards[k] = -1;  // sign(w - |w|)
  }
}

Regression dcmotor_regression(const MotorData& d, const StateVariableFilter& filter, MotorHolds holds,
                              std::vector<std::optional<double>> fixed) {
  std::vector<double> forwards, backwards;
  friction_indicators(d, holds.input, forwards, backwards);
  const FilteredSignal u = filter.run(d.t, d.u, holds.input);
  const FilteredSignal y = filter.run(d.t, d.y, holds.output);
  const FilteredSignal sp = filter.run(d.t, forwards, holds.input);
  const FilteredSignal sm = filter.run(d.t, backwards, holds.input);
  const Eigen::Index n = static_cast<Eigen::Index>(d.t.size());
  Regression r;
  r.names = dcmotor_parameters();
  r.fixed = std::move(fixed);
  // Noise through 1/C stays correlated for a few 1/W (its autocorrelation
  // e^{-W tau}(1 + W tau) is 5e-4 at 10/W): the standard errors allow for
  // that many samples.
  if (n > 1) {
    const double h = (d.t.back() - d.t.front()) / static_cast<double>(n - 1);
    if (h > 0) r.correlation_samples = static_cast<int>(std::min(std::ceil(kCorrelationTimes / (filter.bandwidth() * h)),
                                                                   static_cast<double>(n - 1)));
  }
  r.phi.resize(n);
  r.X.resize(n, 5);
  for (Eigen::Index k = 0; k < n; ++k) {
    const size_t i = static_cast<size_t>(k);
    r.phi(k) = u.f0[i];
    r.X(k, 0) = y.f2[i];
    r.X(k, 1) = y.f1[i];
    r.X(k, 2) = y.f0[i];
    r.X(k, 3) = sp.f0[i];
    r.X(k, 4) = sm.f0[i];
  }
  return r;
}

}  // namespace clyde::interp
