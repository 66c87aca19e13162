#include "tests/blocks/support/beam_reference.hpp"

#include <array>

#include <boost/multiprecision/cpp_complex.hpp>

namespace clyde::test {

namespace {

using Big = boost::multiprecision::cpp_complex_100;

// Gaussian elimination with partial pivoting on a 5x5 system.
std::array<Big, 5> solve(std::array<std::array<Big, 5>, 5> A, std::array<Big, 5> b) {
  for (int c = 0; c < 5; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 5; ++r)
      if (abs(A[r][c]) > abs(A[pivot][c])) pivot = r;
    std::swap(A[c], A[pivot]);
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < 5; ++r) {
      const Big f = A[r][c] / A[c][c];
      for (int k = c; k < 5; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  std::array<Big, 5> x;
  for (int r = 4; r >= 0; --r) {
    Big sum = b[r];
    for (int k = r + 1; k < 5; ++k) sum -= A[r][k] * x[k];
    x[r] = sum / A[r][r];
  }
  return x;
}

}  // namespace

BeamReference beam_reference(double EI_, double rho_, double L_, double I0_, double m_,
                             std::complex<double> s_) {
  const Big EI(EI_), rho(rho_), L(L_), I0(I0_), m(m_), s(s_.real(), s_.imag()), j(0, 1);
  const Big It = I0 + rho * L * L * L / 3 + m * L * L;
  // Eq. 4-15: beta^4 = rho s^2 / (4 EI); e^(+-beta x)(cos, sin)(beta x) span
  // the exponentials e^(r x), r = beta (+-1 +- j).
  const Big beta = sqrt(sqrt(rho * s * s / (4 * EI)));
  const std::array<Big, 4> r = {beta * (1 + j), beta * (1 - j), beta * (-1 + j), beta * (-1 - j)};
  std::array<std::array<Big, 5>, 5> A;
  std::array<Big, 5> b = {0, 0, 0, 0, 1};  // unit torque (eq. 4-9's Gamma)
  for (int k = 0; k < 4; ++k) {
    const Big e = exp(r[k] * L), rk = r[k];
    const Big integral = e * (L / rk - 1 / (rk * rk)) + 1 / (rk * rk);  // of x e^(r x) over [0, L]
    A[0][k] = 1;                                       // 4-10: Y(0) = 0
    A[1][k] = rk;                                      // 4-11: Y'(0) = 0
    A[2][k] = rk * rk * e;                             // 4-12: Y''(L) = 0
    A[3][k] = (m * s * s - EI * rk * rk * rk) * e;     // 4-13
    A[4][k] = m * L * s * s * e + rho * s * s * integral;  // 4-9
  }
  // Theta's columns, from the -Theta x of eq. 4-14.
  A[0][4] = 0;
  A[1][4] = -1;
  A[2][4] = 0;
  A[3][4] = -m * s * s * L + m * L * s * s;
  A[4][4] = It * s * s - m * L * s * s * L - rho * s * s * L * L * L / 3;
  const std::array<Big, 5> x = solve(A, b);
  Big yL = -x[4] * L;
  for (int k = 0; k < 4; ++k) yL += x[k] * exp(r[k] * L);
  auto to_double = [](const Big& v) {
    return std::complex<double>(static_cast<double>(v.real()), static_cast<double>(v.imag()));
  };
  return {to_double(x[4]), to_double(yL), to_double(yL / L + x[4])};
}

}  // namespace clyde::test
