// The growth of a cost with a size: the least-squares slope of log cost
// against log size, so that a benchmark can say "time ~ n^1.02" and catch a
// quadratic.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

namespace clyde::bench {

// Points (size, cost); NaN with fewer than two.
inline double loglog_slope(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [size, cost] : points) {
    const double x = std::log(size), y = std::log(cost);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double k = static_cast<double>(points.size());
  if (points.size() < 2) return std::nan("");
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

}  // namespace clyde::bench
