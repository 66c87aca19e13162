// The edges of a periodic source, t0 + k T, computed by one expression
// wherever they are used, so that a sample at an edge a block returned lands
// exactly in the interval that edge opens (no accumulated sums, no
// off-by-one from rounding).
#pragma once

#include <cstdint>

namespace clyde::blocks::sources {

inline double edge(double t0, double period, int64_t k) { return t0 + static_cast<double>(k) * period; }

// The k with edge(k) <= t < edge(k + 1), or -1 when t < t0.
int64_t interval_index(double t, double t0, double period);

// Where a two-level periodic signal is at t: high for `high` seconds from
// each edge t0 + k T, low for the rest of the period, nothing yet before t0;
// and the next time its level changes (> t).
struct PeriodicPhase {
  enum Level { Before, High, Low } level;
  double next;
};
PeriodicPhase periodic_phase(double t, double t0, double period, double high);

}  // namespace clyde::blocks::sources
