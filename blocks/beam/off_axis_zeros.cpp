#include "blocks/beam/off_axis_zeros.hpp"

#include <cmath>
#include <numbers>

namespace clyde::blocks::beam {

namespace {

using Complex = std::complex<double>;

// The change of arg g along the straight segment a -> b in xi, halving
// the segment while a step turns g by more than 0.3 rad.
double phase_change(const std::function<Complex(Complex)>& f, Complex a, Complex b, Complex fa,
                    Complex fb, int depth) {
  const double turn = std::arg(fb / fa);
  if (depth == 0 || std::abs(turn) < 0.3) return turn;
  const Complex m = 0.5 * (a + b), fm = f(m);
  return phase_change(f, a, m, fa, fm, depth - 1) + phase_change(f, m, b, fm, fb, depth - 1);
}

}  // namespace

std::vector<Complex> off_axis_zeros(const std::function<Complex(Complex)>& g, double scale,
                                    double limit) {
  const auto f = [&](Complex xi) { return g(scale * xi * xi); };
  constexpr int kSectors = 4;
  constexpr double kMargin = 0.002;
  const double width = (std::numbers::pi / 4 - 2 * kMargin) / kSectors;
  std::vector<Complex> zeros;
  for (double r = 0.5; r < limit; r += 1) {
    for (int k = 0; k < kSectors; ++k) {
      const double p0 = kMargin + k * width, p1 = p0 + width;
      // The cell's boundary: out along the inner arc, back along the outer
      // one (clockwise), each arc as 4 chords (the count holds for the
      // polygon as drawn).
      std::vector<Complex> path;
      for (int i = 0; i <= 4; ++i) path.push_back(std::polar(r, p0 + (p1 - p0) * i / 4));
      for (int i = 0; i <= 4; ++i) path.push_back(std::polar(r + 1, p1 - (p1 - p0) * i / 4));
      path.push_back(path.front());
      double turn = 0;
      Complex fa = f(path[0]);
      for (size_t i = 1; i < path.size(); ++i) {
        const Complex fb = f(path[i]);
        turn += phase_change(f, path[i - 1], path[i], fa, fb, 14);
        fa = fb;
      }
      const long count = std::lround(-turn / (2 * std::numbers::pi));  // clockwise
      // The secant method from the cell's middle, in xi, once for each zero
      // the cell holds, dividing out those found.
      std::vector<Complex> found;
      for (long n = 0; n < count; ++n) {
        auto h = [&](Complex xi) {
          Complex v = f(xi);
          for (Complex z : found) v /= xi - z;
          return v;
        };
        Complex x0 = std::polar(r + 0.5, 0.5 * (p0 + p1)) * Complex(1, 0.01 * n),
                x1 = x0 * Complex(1.001, 0.001);
        Complex f0 = h(x0), f1 = h(x1);
        for (int it = 0; it < 100 && f1 != f0; ++it) {
          const Complex x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
          x0 = x1;
          f0 = f1;
          x1 = x2;
          f1 = h(x1);
          if (std::abs(x1 - x0) <= 1e-15 * std::abs(x1)) break;
        }
        if (!std::isfinite(std::abs(x1))) break;
        found.push_back(x1);
      }
      for (Complex xi : found) {
        const double arg = std::arg(xi);
        const Complex s = scale * xi * xi;
        bool known = false;
        for (Complex z : zeros) known = known || std::abs(z - s) <= 1e-9 * std::abs(s);
        if (!known && std::abs(xi) > 0.5 && arg > 0 && arg < std::numbers::pi / 4) zeros.push_back(s);
      }
    }
  }
  return zeros;
}

}  // namespace clyde::blocks::beam
