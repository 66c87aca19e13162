#include "interpreter/analysis/frequency.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include <unsupported/Eigen/FFT>

namespace clyde::interp {
namespace {

// |Y(omega)| of the Hann-windowed, mean-free signal (a direct sum: the
// samples need not be evenly spaced).
double magnitude(const std::vector<double>& t, const std::vector<double>& y, double mean,
                 double omega) {
  const double t0 = t.front(), span = t.back() - t.front();
  std::complex<double> sum = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * (t[i] - t0) / span);
    sum += w * (y[i] - mean) * std::polar(1.0, -omega * t[i]);
  }
  return std::abs(sum);
}

}  // namespace

std::optional<FrequencyEstimate> dominant_frequency(const std::vector<double>& t,
                                                    const std::vector<double>& y,
                                                    std::string& why) {
  if (t.size() < 8 || t.size() != y.size() || !(t.back() > t.front())) {
    why = "too few points to find a frequency";
    return std::nullopt;
  }
  for (double v : y)
    if (!std::isfinite(v)) {
      why = "the signal is not finite everywhere";
      return std::nullopt;
    }
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());

  // Mean crossings, each located by linear interpolation. The period comes
  // from crossings in one direction only: a mean slightly off (a record that
  // is not a whole number of cycles) shifts rising and falling crossings
  // oppositely, and that shift cancels between crossings of one direction.
  std::vector<double> up, down;
  for (size_t i = 1; i < y.size(); ++i) {
    const double a = y[i - 1] - mean, b = y[i] - mean;
    const double at = t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
    if (a < 0 && b >= 0) up.push_back(at);
    if (a > 0 && b <= 0) down.push_back(at);
  }
  const std::vector<double>& times = up.size() >= down.size() ? up : down;
  if (up.size() + down.size() < 3 || times.size() < 2) {
    why = "the signal crosses its mean fewer than three times: no oscillation to measure";
    return std::nullopt;
  }
  FrequencyEstimate f;
  f.crossings = static_cast<int>(up.size() + down.size());
  const double period = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  f.crossings_omega = 2 * std::numbers::pi / period;

  // The spectrum: the peak of a zero-padded FFT (treating the samples as
  // evenly spaced, as communication points are), then golden-section
  // refinement of the peak on the exact windowed sum.
  const double span = t.back() - t.front();
  const double dt = span / static_cast<double>(t.size() - 1);
  size_t size = 1;
  while (size < 4 * t.size()) size *= 2;
  std::vector<double> padded(size, 0.0);
  for (size_t i = 0; i < t.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * (t[i] - t.front()) / span);
    padded[i] = w * (y[i] - mean);
  }
  std::vector<std::complex<double>> spectrum;
  Eigen::FFT<double> fft;
  fft.fwd(spectrum, padded);
  size_t peak = 1;
  for (size_t k = 1; k < size / 2; ++k)
    if (std::abs(spectrum[k]) > std::abs(spectrum[peak])) peak = k;
  const double bin = 2 * std::numbers::pi / (static_cast<double>(size) * dt);
  const double best = static_cast<double>(peak) * bin;
  double a = best - bin, b = best + bin;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 60; ++i) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (magnitude(t, y, mean, c) > magnitude(t, y, mean, d))
      b = d;
    else
      a = c;
  }
  f.spectrum_omega = (a + b) / 2;
  return f;
}

}  // namespace clyde::interp
