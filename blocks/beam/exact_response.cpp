#include "blocks/beam/exact_response.hpp"

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace clyde::blocks::beam {

namespace {

using Matrix5 = Eigen::Matrix<Complex, 5, 5>;
using Vector5 = Eigen::Matrix<Complex, 5, 1>;

// Where the power series stop and the exponentials start: at |z| = 16
// (|r| = 2) the series' largest term is 16/4! and the exponentials are
// still well apart.
constexpr double kSeriesLimit = 16;

// The dimensionless solution for Gamma L / EI = 1.
struct Solution {
  Complex theta, deflection, tip;  // Theta, y(L)/L, W(1)
};

// S_0..S_3 at t, and (S_1(t) - t)/z.
struct Krylov {
  std::array<Complex, 4> S;
  Complex s1_excess;
};

Krylov krylov(Complex z, double t) {
  Krylov k{};
  k.S = {t <= 0 ? 1.0 : 0.0, 0.0, 0.0, 0.0};
  if (t <= 0) return k;  // at the force itself: S_0 = 1, the others 0
  const double t4 = t * t * t * t;
  std::array<Complex, 4> term = {1.0, t, t * t / 2, t * t * t / 6};
  k.S = term;
  // (S_1 - t)/z = sum over n >= 1 of z^(n-1) t^(4n+1)/(4n+1)!, summed as such.
  Complex excess = t4 * t / 120;
  k.s1_excess = excess;
  for (int n = 1; n < 40; ++n) {
    bool small = true;
    for (int i = 0; i < 4; ++i) {
      const double d = (4.0 * n + i) * (4.0 * n + i - 1) * (4.0 * n + i - 2) * (4.0 * n + i - 3);
      term[static_cast<size_t>(i)] *= z * t4 / d;
      k.S[static_cast<size_t>(i)] += term[static_cast<size_t>(i)];
      small = small && std::abs(term[static_cast<size_t>(i)]) <=
                           1e-18 * std::abs(k.S[static_cast<size_t>(i)]);
    }
    excess *= z * t4 / ((4.0 * n + 5) * (4.0 * n + 4) * (4.0 * n + 3) * (4.0 * n + 2));
    k.s1_excess += excess;
    if (small && std::abs(excess) <= 1e-18 * std::abs(k.s1_excess)) break;
  }
  return k;
}

Solution by_series(const BeamParameters& p, Complex z) {
  const double Ih = p.hub_ratio(), Mt = p.tip_ratio();
  const double ah = p.a / p.L;
  const Complex force = p.a > 0 ? 1 / ah : 0, hub = p.a > 0 ? 0 : 1;
  const Krylov e = krylov(z, 1), f = krylov(z, 1 - ah);
  const auto& S = e.S;
  const auto& F = f.S;
  // Unknowns (Theta' = z Theta, c2, c3): W = Theta S1 + c2 S2 + c3 S3 + force H S3(xi - ah).
  Eigen::Matrix3cd A;
  Eigen::Vector3cd b;
  A << -Ih, -1, 0,                                                  // hub: -Ih Theta' - W''(0) = hub
      S[3], S[0], S[1],                                             // W''(1) = 0
      S[2] + Mt * S[1], z * (S[3] + Mt * S[2]), S[0] + Mt * z * S[3];  // W'''(1) + Mt z W(1) = 0
  // Past the force (xi >= ah, the tip included: its shear carries a force at the tip).
  b << hub, -force * F[1], -force * (F[0] + Mt * z * F[3]);
  const Eigen::Vector3cd u = A.partialPivLu().solve(b);
  const Complex theta_scaled = u(0), c2 = u(1), c3 = u(2);
  Solution out;
  out.theta = theta_scaled / z;
  out.deflection = theta_scaled * e.s1_excess + c2 * S[2] + c3 * S[3] + force * F[3];
  out.tip = out.theta + out.deflection;
  return out;
}

Solution by_exponentials(const BeamParameters& p, Complex z) {
  const double Ih = p.hub_ratio(), Mt = p.tip_ratio();
  const double ah = p.a / p.L;
  const Complex force = p.a > 0 ? 1 / ah : 0, hub = p.a > 0 ? 0 : 1;
  // nu: the fourth root of z in the first quadrant (arg in [0, pi/2)), so
  // that -nu and j nu decay for increasing xi; the roots are nu j^k.
  const Complex j(0, 1);
  Complex nu = std::sqrt(std::sqrt(z));
  while (!(nu.real() > 0 && nu.imag() >= 0)) nu *= j;
  const std::array<Complex, 4> r = {nu, j * nu, -nu, -j * nu};
  const double mag = std::abs(nu);
  Matrix5 A;
  Vector5 b;
  Complex phi1[4];
  for (int k = 0; k < 4; ++k) {
    const Complex rk = r[static_cast<size_t>(k)];
    const bool grows = rk.real() > 0;
    const Complex at0 = grows ? std::exp(-rk) : 1.0, at1 = grows ? 1.0 : std::exp(rk);
    phi1[k] = at1;
    A(0, k) = at0;
    A(1, k) = rk * at0 / mag;
    A(2, k) = rk * rk * at1 / (mag * mag);
    A(3, k) = (rk * rk * rk + Mt * z) * at1 / (mag * mag * mag + Mt * mag * mag * mag * mag);
    A(4, k) = -rk * rk * at0 / (mag * mag + Ih * mag * mag * mag * mag);
  }
  A(0, 4) = 0;
  A(1, 4) = -1 / mag;
  A(2, 4) = 0;
  A(3, 4) = 0;
  A(4, 4) = -Ih * z / (mag * mag + Ih * mag * mag * mag * mag);
  // The force's particular solution force g(xi - ah), g the free beam's
  // response to a unit point load: g(t) = alpha e^(-nu|t|) + beta e^(j nu|t|),
  // alpha = -1/(4 nu^3), beta = j/(4 nu^3) (g'(0) = 0, g''' jumps by 1).
  auto g = [&](double t, int d) {  // d-th derivative
    if (p.a <= 0) return Complex(0);
    const double u = std::abs(t);
    const Complex alpha = -1.0 / (4.0 * nu * nu * nu), beta = j / (4.0 * nu * nu * nu);
    const Complex value = alpha * std::pow(-nu, d) * std::exp(-nu * u) +
                          beta * std::pow(j * nu, d) * std::exp(j * nu * u);
    return t < 0 && d % 2 == 1 ? -value : value;
  };
  const double left = -ah, right = 1 - ah;  // the ends relative to the force
  b(0) = -force * g(left, 0);
  b(1) = -force * g(left, 1) / mag;
  b(2) = -force * g(right, 2) / (mag * mag);
  b(3) = -force * (g(right, 3) + Mt * z * g(right, 0)) / (mag * mag * mag + Mt * mag * mag * mag * mag);
  b(4) = (hub + force * g(left, 2)) / (mag * mag + Ih * mag * mag * mag * mag);
  const Vector5 u = A.partialPivLu().solve(b);
  Solution out;
  out.theta = u(4);
  out.tip = force * g(right, 0);
  for (int k = 0; k < 4; ++k) out.tip += u(k) * phi1[k];
  out.deflection = out.tip - out.theta;
  return out;
}

}  // namespace

Channels exact_response(const BeamParameters& p, Complex s) {
  const double L = p.L;
  const Complex z = -p.rho * s * s * L * L * L * L / p.EI;
  const Solution u = std::abs(z) <= kSeriesLimit ? by_series(p, z) : by_exponentials(p, z);
  const double unit = L / p.EI;  // Gamma L / EI = 1
  return {.theta = u.theta * unit, .deflection = u.deflection * unit * L, .tip_angle = u.tip * unit};
}

}  // namespace clyde::blocks::beam
