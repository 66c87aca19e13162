// A column of samples read as a signal of time: held from each sample to the
// next (zero-order hold) or interpolated linearly between them; before the
// first sample and after the last the end values hold. `import` and `table`
// use these, so both read a file the same way.
#pragma once

#include <cstddef>
#include <vector>

namespace clyde::blocks {

// The number of samples at or before t: 0 before the first, time.size()
// from the last on (time strictly increasing).
size_t samples_up_to(const std::vector<double>& time, double t);

double zero_order_hold(const std::vector<double>& time, const std::vector<double>& value, double t);
double linear_hold(const std::vector<double>& time, const std::vector<double>& value, double t);

}  // namespace clyde::blocks
