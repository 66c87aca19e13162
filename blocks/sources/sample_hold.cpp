#include "blocks/sources/sample_hold.hpp"

#include <algorithm>

namespace clyde::blocks {

size_t samples_up_to(const std::vector<double>& time, double t) {
  return static_cast<size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
}

double zero_order_hold(const std::vector<double>& time, const std::vector<double>& value, double t) {
  const size_t n = samples_up_to(time, t);
  return value[n == 0 ? 0 : n - 1];
}

double linear_hold(const std::vector<double>& time, const std::vector<double>& value, double t) {
  const size_t hi = samples_up_to(time, t);
  if (hi == 0) return value.front();
  if (hi == time.size()) return value.back();
  const double t0 = time[hi - 1], t1 = time[hi];
  const double w = (t - t0) / (t1 - t0);
  return value[hi - 1] + w * (value[hi] - value[hi - 1]);
}

}  // namespace clyde::blocks
