// Dual numbers for forward-mode automatic differentiation of the tape: a
// value and its derivatives along N directions at once (the tangents). The
// tape's operation rows (op_table.hpp) are expanded over this type with the
// functions below found by argument-dependent lookup, so every operation is
// differentiated by the chain rule applied to its one written formula.
//
// Where a derivative is infinite (sqrt, log, asin at the edge of their
// domain, pow of 0) a zero tangent stays zero: a direction that does not
// move the operand does not move the result, instead of 0 * inf = NaN.
// Comparisons compare values: a relation, floor or sign has derivative zero.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace clyde::interp::ad {

template <int N>
struct Dual {
  double v = 0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // a constant: zero tangents  NOLINT
};

namespace detail {
// f(x) with f'(x) = df, applied to x's tangents.
template <int N>
inline Dual<N> chain(const Dual<N>& x, double f, double df) {
  Dual<N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = x.d[i] == 0 ? 0.0 : df * x.d[i];
  return r;
}
}  // namespace detail

// ---- arithmetic ----
template <int N>
inline Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v + b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v - b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a) {
  Dual<N> r(-a.v);
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <int N>
inline Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v * b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int N>
inline Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  const double q = a.v / b.v;
  Dual<N> r(q);
  for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - q * b.d[i]) / b.v;
  return r;
}

// ---- comparisons: of the values ----
#define CLYDE_DUAL_COMPARE(op)                                                             \
  template <int N>                                                                         \
  inline bool operator op(const Dual<N>& a, const Dual<N>& b) { return a.v op b.v; }       \
  template <int N>                                                                         \
  inline bool operator op(const Dual<N>& a, double b) { return a.v op b; }                 \
  template <int N>                                                                         \
  inline bool operator op(double a, const Dual<N>& b) { return a op b.v; }
CLYDE_DUAL_COMPARE(<)
CLYDE_DUAL_COMPARE(<=)
CLYDE_DUAL_COMPARE(>)
CLYDE_DUAL_COMPARE(>=)
CLYDE_DUAL_COMPARE(==)
CLYDE_DUAL_COMPARE(!=)
#undef CLYDE_DUAL_COMPARE

// ---- functions of one argument ----
template <int N>
inline Dual<N> sin(const Dual<N>& x) { return detail::chain(x, std::sin(x.v), std::cos(x.v)); }
template <int N>
inline Dual<N> cos(const Dual<N>& x) { return detail::chain(x, std::cos(x.v), -std::sin(x.v)); }
template <int N>
inline Dual<N> tan(const Dual<N>& x) {
  const double t = std::tan(x.v);
  return detail::chain(x, t, 1 + t * t);
}
template <int N>
inline Dual<N> asin(const Dual<N>& x) {
  return detail::chain(x, std::asin(x.v), 1 / std::sqrt(1 - x.v * x.v));
}
template <int N>
inline Dual<N> acos(const Dual<N>& x) {
  return detail::chain(x, std::acos(x.v), -1 / std::sqrt(1 - x.v * x.v));
}
template <int N>
inline Dual<N> atan(const Dual<N>& x) { return detail::chain(x, std::atan(x.v), 1 / (1 + x.v * x.v)); }
template <int N>
inline Dual<N> sinh(const Dual<N>& x) { return detail::chain(x, std::sinh(x.v), std::cosh(x.v)); }
template <int N>
inline Dual<N> cosh(const Dual<N>& x) { return detail::chain(x, std::cosh(x.v), std::sinh(x.v)); }
template <int N>
inline Dual<N> tanh(const Dual<N>& x) {
  const double t = std::tanh(x.v);
  return detail::chain(x, t, 1 - t * t);
}
template <int N>
inline Dual<N> exp(const Dual<N>& x) {
  const double e = std::exp(x.v);
  return detail::chain(x, e, e);
}
template <int N>
inline Dual<N> log(const Dual<N>& x) { return detail::chain(x, std::log(x.v), 1 / x.v); }
template <int N>
inline Dual<N> log10(const Dual<N>& x) {
  return detail::chain(x, std::log10(x.v), 1 / (x.v * std::numbers::ln10));
}
template <int N>
inline Dual<N> sqrt(const Dual<N>& x) {
  const double s = std::sqrt(x.v);
  return detail::chain(x, s, 0.5 / s);
}
// |x|' = sign(x), taken as +1 at 0 (a locked abs follows its mode instead).
template <int N>
inline Dual<N> fabs(const Dual<N>& x) { return x.v < 0 ? -x : x; }
template <int N>
inline Dual<N> floor(const Dual<N>& x) { return Dual<N>(std::floor(x.v)); }

// ---- functions of two arguments ----
template <int N>
inline Dual<N> pow(const Dual<N>& a, const Dual<N>& b) {
  const double p = std::pow(a.v, b.v);
  Dual<N> r(p);
  for (int i = 0; i < N; ++i) {
    double t = 0;
    if (a.d[i] != 0) t += b.v * std::pow(a.v, b.v - 1) * a.d[i];
    if (b.d[i] != 0) t += std::log(a.v) * p * b.d[i];
    r.d[i] = t;
  }
  return r;
}
template <int N>
inline Dual<N> atan2(const Dual<N>& a, const Dual<N>& b) {
  const double r2 = a.v * a.v + b.v * b.v;
  Dual<N> r(std::atan2(a.v, b.v));
  for (int i = 0; i < N; ++i) r.d[i] = (b.v * a.d[i] - a.v * b.d[i]) / r2;
  return r;
}
}  // namespace clyde::interp::ad
