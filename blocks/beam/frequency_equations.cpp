#include "blocks/beam/frequency_equations.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/toms748_solve.hpp>

namespace clyde::blocks::beam {

double clamped_free(double x) { return std::cos(x) + 1 / std::cosh(x); }

double pinned_free(double x) { return std::sin(x) - std::cos(x) * std::tanh(x); }

double hub_beam_tip(double x, double Ih, double Mt) {
  const double p = Ih * x * x * x, q = Mt * x;
  const double c = std::cos(x), s = std::sin(x), th = std::tanh(x), sech = 1 / std::cosh(x);
  const double d = (1 - p * q) * (s - c * th) + 2 * q * s * th + p * (sech + c);
  return d / ((1 + p) * (1 + q));
}

std::vector<double> real_roots(const std::function<double(double)>& f, int count, double step,
                               double limit) {
  std::vector<double> roots;
  if (count <= 0) return roots;
  // The grid: geometric from 1e-3 step to step/8, then uniform.
  double x0 = 1e-3 * step, f0 = f(x0);
  auto next = [&](double x) { return x < step / 8 ? x * 2 : x + step; };
  const boost::math::tools::eps_tolerance<double> tol(std::numeric_limits<double>::digits - 1);
  while (static_cast<int>(roots.size()) < count && x0 < limit) {
    const double x1 = next(x0), f1 = f(x1);
    if (f1 == 0) {
      roots.push_back(x1);
    } else if (f0 != 0 && (f0 < 0) != (f1 < 0)) {
      std::uintmax_t iterations = 200;
      const auto bracket = boost::math::tools::toms748_solve(f, x0, x1, f0, f1, tol, iterations);
      roots.push_back(0.5 * (bracket.first + bracket.second));
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

}  // namespace clyde::blocks::beam
