#include "blocks/sources/edges.hpp"

#include <cmath>

namespace clyde::blocks::sources {

int64_t interval_index(double t, double t0, double period) {
  if (t < t0) return -1;
  // floor gives k to within rounding; the comparisons below use edge(), as
  // every caller does, so they decide.
  auto k = static_cast<int64_t>(std::floor((t - t0) / period));
  while (k > 0 && edge(t0, period, k) > t) --k;
  while (edge(t0, period, k + 1) <= t) ++k;
  return k;
}

PeriodicPhase periodic_phase(double t, double t0, double period, double high) {
  const int64_t k = interval_index(t, t0, period);
  if (k < 0) return {PeriodicPhase::Before, t0};
  const double fall = edge(t0, period, k) + high;
  if (t < fall) return {PeriodicPhase::High, fall};
  return {PeriodicPhase::Low, edge(t0, period, k + 1)};
}

}  // namespace clyde::blocks::sources
