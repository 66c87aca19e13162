// Comparing stored columns of one run, for the tests that simulate two
// models side by side in one session (a generated system or block beside
// the arm block): a column by name, and the largest difference between
// pairs of them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "interpreter/run/results.hpp"

namespace clyde::test {

// A stored column: "q1[x]" is stored under that name where q1 alone would
// be ambiguous (a generated system's Q1: names are not case-sensitive), as
// "q1" otherwise. -1 when there is neither.
inline int stored_column(const interp::Results& r, const std::string& name) {
  const int c = r.column_of(name);
  return c >= 0 || name.find('[') == std::string::npos ? c : r.column_of(name.substr(0, name.find('[')));
}

// The largest difference between stored columns a[k] and b[k] over the run
// (a failure, and 1e300, for a column not stored).
inline double largest_difference(const interp::Results& r, const std::vector<std::string>& a,
                                 const std::vector<std::string>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const int ca = stored_column(r, a[k]), cb = stored_column(r, b[k]);
    EXPECT_GE(ca, 0) << a[k];
    EXPECT_GE(cb, 0) << b[k];
    if (ca < 0 || cb < 0) return 1e300;
    for (std::size_t row = 0; row < r.rows(); ++row)
      worst = std::max(worst, std::abs(r.at(row, static_cast<std::size_t>(ca)) -
                                       r.at(row, static_cast<std::size_t>(cb))));
  }
  return worst;
}

}  // namespace clyde::test
