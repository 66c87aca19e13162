#include "blocks/beam/exact_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "blocks/beam/frequency_equations.hpp"
#include "blocks/beam/off_axis_zeros.hpp"

namespace clyde::blocks::beam {

namespace {

// Roots of the frequency functions lie about pi apart in x = lambda L; a
// grid of pi/16 separates them with room to spare.
constexpr double kStep = std::numbers::pi / 16;

// How far in x to look for `pairs` roots: the real-axis zeros lie 4.44
// apart (x = sqrt 2 k with tan k = -tanh k), the rest about pi.
double search_limit(int pairs) { return 5.0 * (pairs + 2); }

Complex at(const BeamParameters& p, Channel which, Complex s) {
  return channel_value(exact_response(p, s), which);
}

// Each root x once as s = +-(j) omega, merged by magnitude.
void add_pairs(std::vector<std::pair<double, Complex>>& out, const std::vector<double>& xs,
               double scale, bool imaginary) {
  for (double x : xs) {
    const double w = x * x * scale;
    const Complex s = imaginary ? Complex(0, w) : Complex(w, 0);
    out.push_back({w, s});
    out.push_back({w, -s});
  }
}

}  // namespace

Complex channel_value(const Channels& c, Channel which) {
  switch (which) {
    case Channel::Theta: return c.theta;
    case Channel::Deflection: return c.deflection;
    case Channel::TipAngle: return c.tip_angle;
  }
  return c.tip_angle;
}

std::vector<double> flexible_frequencies(const BeamParameters& p, int count) {
  const double Ih = p.hub_ratio(), Mt = p.tip_ratio(), w0 = p.frequency_scale();
  std::vector<double> x =
      real_roots([&](double v) { return hub_beam_tip(v, Ih, Mt); }, count, kStep, search_limit(count));
  for (double& v : x) v = v * v * w0;
  return x;
}

std::vector<Complex> channel_zeros(const BeamParameters& p, Channel which, int count) {
  const int pairs = (count + 1) / 2;
  const double Ih = p.hub_ratio(), Mt = p.tip_ratio(), w0 = p.frequency_scale();
  const double limit = search_limit(pairs);
  auto imaginary = [&](double x) {
    const Complex g = at(p, which, Complex(0, x * x * w0));
    return x * g.real() * hub_beam_tip(x, Ih, Mt);
  };
  auto real = [&](double x) {
    const double sigma = x * x * w0;
    return (sigma * sigma * at(p, which, Complex(sigma, 0))).real();
  };
  const std::vector<double> on_imaginary = real_roots(imaginary, pairs, kStep, limit);
  // Only real zeros smaller than the last imaginary one found can be among the first.
  const double real_limit =
      static_cast<int>(on_imaginary.size()) == pairs ? on_imaginary.back() : limit;
  const std::vector<double> on_real = real_roots(real, pairs, kStep, real_limit);
  std::vector<std::pair<double, Complex>> all;
  add_pairs(all, on_imaginary, w0, true);
  add_pairs(all, on_real, w0, false);
  // The forced beam's channels may vanish off the axes too, in fours:
  // s, its conjugate and their negatives (G is a real function of s^2).
  // The torqued beam's do not (the argument principle finds none; tested).
  if (p.a > 0) {
    const double off_limit = std::max(real_limit, on_real.empty() ? 0.0 : on_real.back());
    for (Complex z : off_axis_zeros([&](Complex s) { return at(p, which, s); }, w0, off_limit))
      for (Complex e : {z, std::conj(z), -std::conj(z), -z}) all.push_back({std::abs(z), e});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& l, const auto& r) { return l.first < r.first; });
  std::vector<Complex> zeros;
  for (const auto& z : all)
    if (static_cast<int>(zeros.size()) < count) zeros.push_back(z.second);
  return zeros;
}

std::array<double, 3> residues(const BeamParameters& p, double omega, double radius) {
  constexpr int kPoints = 32;
  const Complex pole(0, omega);
  std::array<Complex, 3> sum = {};
  for (int i = 0; i < kPoints; ++i) {
    const Complex offset = std::polar(radius, 2 * std::numbers::pi * (i + 0.5) / kPoints);
    const Channels g = exact_response(p, pole + offset);
    sum[0] += g.theta * offset;
    sum[1] += g.deflection * offset;
    sum[2] += g.tip_angle * offset;
  }
  // The residue in s, times d(s^2)/ds = 2 j omega: the residue in s^2.
  std::array<double, 3> out;
  for (size_t c = 0; c < 3; ++c) out[c] = (sum[c] / double(kPoints) * 2.0 * pole).real();
  return out;
}

interp::StateSpace modal_state_space(const BeamParameters& p, int modes) {
  const std::vector<double> w = flexible_frequencies(p, modes + 1);
  const int n = 2 * (modes + 1);
  interp::StateSpace ss{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                        Eigen::MatrixXd::Zero(3, n), Eigen::MatrixXd::Zero(3, 1)};
  // The rigid body: theta and the tip angle see tau/(I_t s^2), y(L) nothing.
  ss.A(0, 1) = 1;
  ss.B(1, 0) = 1 / p.total_inertia();
  ss.C(0, 0) = 1;
  ss.C(2, 0) = 1;
  for (int k = 1; k <= modes && k <= static_cast<int>(w.size()); ++k) {
    const double omega = w[static_cast<size_t>(k - 1)];
    const double below = k == 1 ? omega : omega - w[static_cast<size_t>(k - 2)];
    const double above = static_cast<size_t>(k) < w.size() ? w[static_cast<size_t>(k)] - omega : below;
    const double radius = 0.25 * std::min(below, above);
    const int q = 2 * k;
    ss.A(q, q + 1) = 1;
    ss.A(q + 1, q) = -omega * omega;
    ss.B(q + 1, 0) = 1;
    const std::array<double, 3> r = residues(p, omega, radius);
    for (int c = 0; c < 3; ++c) ss.C(c, q) = r[static_cast<size_t>(c)];
  }
  return ss;
}

Complex ExactAnalysis::response(int output, int, Complex s) const {
  if (output < 0 || output > 2) return {std::nan(""), std::nan("")};
  return at(p_, static_cast<Channel>(output), s);
}

std::vector<Complex> ExactAnalysis::poles(int count) const {
  std::vector<Complex> poles;
  for (int i = 0; i < 2 && i < count; ++i) poles.push_back(0);  // the rigid body
  for (double w : flexible_frequencies(p_, std::max(0, (count - 1) / 2))) {
    for (double sign : {1.0, -1.0})
      if (static_cast<int>(poles.size()) < count) poles.push_back(Complex(0, sign * w));
  }
  return poles;
}

std::vector<Complex> ExactAnalysis::zeros(int output, int, int count) const {
  if (output < 0 || output > 2) return {};
  return channel_zeros(p_, static_cast<Channel>(output), count);
}

interp::StateSpace ExactAnalysis::modal_realisation(int modes) const {
  return modal_state_space(p_, modes);
}

std::string ExactAnalysis::realisation_description(int modes) const {
  return "modal expansion, " + std::to_string(modes) +
         " modes (the rigid body exact, each flexible mode's residue from G itself)";
}

}  // namespace clyde::blocks::beam
