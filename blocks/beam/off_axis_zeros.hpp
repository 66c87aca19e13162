// Zeros of a beam transfer function off both axes, which the forced beam's
// channels can have (with the force at the tip, y(L) has a quadruple
// +-192.81 +-1304.20j for section 4.6's beam): the argument principle on
// cells of the open first quadrant, then the secant method in each cell
// that holds one.
#pragma once

#include <complex>
#include <functional>
#include <vector>

namespace clyde::blocks::beam {

// The zeros s = scale xi^2 of g in the open first quadrant of s, for
// 0.5 < |xi| < limit: cells of the sector 0 < arg xi < pi/4 one unit of xi
// deep (zeros of the beam lie about pi apart in xi) and a quarter of the
// sector wide, up to 0.002 rad from its edges; each cell's boundary sampled
// until the phase of g moves by less than 0.3 rad a step. g must be
// analytic there (the beam's poles lie on the imaginary axis).
std::vector<std::complex<double>> off_axis_zeros(
    const std::function<std::complex<double>(std::complex<double>)>& g, double scale, double limit);

}  // namespace clyde::blocks::beam
