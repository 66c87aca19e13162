#include "tests/blocks/support/beam_roots.hpp"

#include <cmath>
#include <numbers>

namespace clyde::blocks::test {

namespace {

template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15 * b; ++i) {
    const double c = 0.5 * (a + b), fc = f(c);
    if ((fc < 0) == (fa < 0))
      a = c, fa = fc;
    else
      b = c;
  }
  return 0.5 * (a + b);
}

}  // namespace

// Both equations multiplied by 2 e^-x, so that cosh and sinh do not overflow.
double pinned_free_root(int k) {
  const double pi = std::numbers::pi;
  // sin x cosh x - cos x sinh x changes sign once in [k pi, k pi + pi/2].
  return bisect([](double x) {
    const double e = std::exp(-2 * x);
    return std::sin(x) * (1 + e) - std::cos(x) * (1 - e);
  }, k * pi, k * pi + pi / 2);
}

double clamped_free_root(int k) {
  const double pi = std::numbers::pi;
  // cos x cosh x + 1 changes sign once in [(k-1) pi, k pi].
  return bisect([](double x) {
    return std::cos(x) * (1 + std::exp(-2 * x)) + 2 * std::exp(-x);
  }, (k - 1) * pi, k * pi);
}

double beam_frequency(double beta_l, double EI, double rho, double L) {
  return beta_l * beta_l * std::sqrt(EI / (rho * L * L * L * L));
}

}  // namespace clyde::blocks::test
