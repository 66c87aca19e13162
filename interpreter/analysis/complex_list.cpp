#include "interpreter/analysis/complex_list.hpp"

#include <algorithm>
#include <cmath>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

namespace {

bool conjugates(std::complex<double> a, std::complex<double> b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return a.imag() != 0 && std::abs(a - std::conj(b)) <= 1e-9 * scale;
}

}  // namespace

void sort_by_magnitude(std::vector<std::complex<double>>& values) {
  // A pair's magnitudes may differ in the last bit; compare them rounded so
  // that the pair stays together and real parts decide.
  auto rounded = [](double x) { return x == 0 ? 0 : std::round(x * 1e12) / 1e12; };
  std::stable_sort(values.begin(), values.end(),
                   [&](std::complex<double> a, std::complex<double> b) {
                     const double ma = std::abs(a), mb = std::abs(b);
                     const double scale = std::max({ma, mb, 1e-300});
                     if (std::abs(ma - mb) > 1e-12 * scale) return ma < mb;
                     if (rounded(a.real() / scale) != rounded(b.real() / scale))
                       return a.real() < b.real();
                     if (std::abs(a.imag()) != std::abs(b.imag()))
                       return std::abs(a.imag()) < std::abs(b.imag());
                     return a.imag() > b.imag();
                   });
}

std::vector<std::string> complex_lines(const std::vector<std::complex<double>>& v, int digits) {
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) {
    // -0 prints as 0.
    const std::complex<double> z(v[i].real() + 0.0, v[i].imag() + 0.0);
    if (i + 1 < v.size() && conjugates(z, v[i + 1])) {
      const double re = (z.real() + v[i + 1].real()) / 2 + 0.0;
      const double im = (std::abs(z.imag()) + std::abs(v[i + 1].imag())) / 2;
      out.push_back(format_number(re, digits) + " ± " + format_number(im, digits) + " j");
      ++i;
    } else if (z.imag() == 0) {
      out.push_back(format_number(z.real(), digits));
    } else {  // a lone complex value (a complex root without its partner)
      out.push_back(format_number(z.real(), digits) + (z.imag() < 0 ? " - " : " + ") +
                    format_number(std::abs(z.imag()), digits) + " j");
    }
  }
  return out;
}

std::vector<std::complex<double>> first_values(const std::vector<std::complex<double>>& v,
                                               int count) {
  const size_t want = static_cast<size_t>(std::max(count, 0));
  size_t n = 0;
  while (n < v.size() && n < want) n += n + 1 < v.size() && conjugates(v[n], v[n + 1]) ? 2 : 1;
  return {v.begin(), v.begin() + static_cast<long>(n)};
}

}  // namespace clyde::interp
