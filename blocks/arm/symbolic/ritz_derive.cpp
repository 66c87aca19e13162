// The Ritz-Kantorovitch link of ritz_derive.hpp: energies from eqs. 4-34,
// 4-35 integrated over the beam, then Lagrange's equations.
#include "blocks/arm/symbolic/ritz_derive.hpp"

#include <stdexcept>

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

const RitzSymbols& ritz_symbols() {
  static const RitzSymbols s;
  return s;
}

namespace {

// int_0^L e dx of a polynomial in x, term by term: GiNaC's integral() would
// do the same with more bookkeeping.
ex integrate(const ex& e, const GiNaC::symbol& x, const ex& L) {
  const ex p = e.expand();
  ex out = 0;
  for (int k = p.ldegree(x); k <= p.degree(x); ++k) out += p.coeff(x, k) * GiNaC::pow(L, k + 1) / (k + 1);
  return out;
}

// d/dq_i: theta (i = 1) enters through c1 = cos theta and s1 = sin theta.
ex diff_coordinate(const ex& e, int i) {
  const JointSymbols& js = joint(i);
  if (i > 1) return e.diff(js.q).expand();
  return (-js.s * e.diff(js.c) + js.c * e.diff(js.s)).expand();
}

}  // namespace

RitzDynamics derive_ritz(int n, RitzGravity gravity) {
  if (n < 2 || n > 12) throw std::invalid_argument("the Ritz model needs 2 <= n <= 12 coordinates");
  const RitzSymbols& p = ritz_symbols();
  const GiNaC::symbol x("x");
  const JointSymbols& th = joint(1);
  ex y = 0, yt = 0;  // beta_0 = beta_1 = 0: the clamp
  for (int k = 2; k <= n; ++k) {
    y += joint(k).q * GiNaC::pow(x, k);
    yt += joint(k).qd * GiNaC::pow(x, k);
  }
  const ex c = th.c, s = th.s;
  const ex X0 = x * c - y * s, Y0 = x * s + y * c;                   // eqs. 4-34, 4-35
  // Their time derivatives: d/dt c = -s theta', d/dt s = c theta'.
  const ex Xt = th.qd * (-x * s - y * c) - yt * s;
  const ex Yt = th.qd * (x * c - y * s) + yt * c;
  // |v|^2 with sin^2 = 1 - cos^2: the rotation drops out, as it must.
  const ex v2 = reduce_trig(Xt * Xt + Yt * Yt, 1);
  RitzDynamics out;
  out.n = n;
  out.kinetic = (p.I0 * th.qd * th.qd + p.rho * integrate(v2, x, p.L) + p.m * v2.subs(x == p.L)).expand() / 2;
  const ex ypp = y.diff(x, 2);
  const ex height = gravity == RitzGravity::AlongX0 ? -X0 : Y0;  // potential per unit mass and g
  out.potential = (p.EI * integrate(ypp * ypp, x, p.L) / 2 +
                   p.g * (p.rho * integrate(height, x, p.L) + p.m * height.subs(x == p.L)))
                      .expand();
  out.kinetic = out.kinetic.expand();
  const auto at = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
  out.d.resize(at(n, 0));
  out.h.resize(at(n, 0));
  out.h_christoffel.assign(at(n, 0), 0);
  for (int i = 0; i < n; ++i) {
    const ex dk = out.kinetic.diff(joint(i + 1).qd);
    for (int j = 0; j < n; ++j) {
      out.d[at(i, j)] = dk.diff(joint(j + 1).qd).expand();  // 2-19
      out.h[at(i, j)] = diff_coordinate(dk, j + 1);           // 2-20
    }
    const ex dp = diff_coordinate(out.potential, i + 1);
    out.c_potential.push_back(dp);
    out.c.push_back((-diff_coordinate(out.kinetic, i + 1) + dp).expand());  // 2-21
  }
  // Gamma_ijk = (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i) / 2.
  std::vector<ex> dd(at(n, 0) * static_cast<std::size_t>(n));  // dD_ij/dq_k at (i*n+j)*n+k
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) dd[at(i, j) * n + k] = diff_coordinate(out.d[at(i, j)], k + 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      ex hij = 0;
      for (int k = 0; k < n; ++k)
        hij += (dd[at(i, j) * n + k] + dd[at(i, k) * n + j] - dd[at(j, k) * n + i]) * joint(k + 1).qd;
      out.h_christoffel[at(i, j)] = (hij / 2).expand();
    }
  return out;
}

}  // namespace clyde::blocks::arm::symbolic
