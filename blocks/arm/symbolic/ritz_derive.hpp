// Thesis section 4.4 derived symbolically: the one-link flexible arm by the
// Ritz-Kantorovitch method, D q'' + H q' + C = tau (eq. 4-36), for any order
// n, as the thesis did in REDUCE (appendix 3 prints n = 6).
//
// The link: a uniform Euler-Bernoulli beam (EI, rho, L) clamped to a hub of
// inertia I0 turning by theta, a point mass m at its tip. Its deflection is
// y(x, t) = sum_{k=0..n} beta_k(t) x^k with beta_0 = beta_1 = 0 (the clamp:
// y(t,0) = y'(t,0) = 0), a point of it in the base frame (eqs. 4-34, 4-35)
//   X0 = x cos(theta) - y sin(theta),  Y0 = x sin(theta) + y cos(theta).
// The coordinates are the thesis's: q1 = theta, q_k = beta_k (k = 2..n), so
// D, H, C are directly comparable with appendix 3 (beam_ritz's q_k are
// beta_k L^k: the same model scaled by T = diag(1, L^2, ..., L^n)).
//
// Energies: K = I0 theta'^2/2 + int_0^L w |(X0, Y0)'|^2 dx / 2 with the mass
// w = rho + m delta(x - L); P = EI/2 int_0^L y''^2 dx + gravity's. Then, as
// chapter 2's Lagrange-Euler (eqs. 2-19..2-21, derive.hpp):
//   D = d2K/dq'dq',  H(i,j) = d2K/dq'_i dq_j,  C = -d(K - P)/dq,
// the form appendix 3 prints (its H has only the hub's row; the beam's
// centrifugal stiffening is in C). The Christoffel form of the Coriolis
// matrix (D' - 2H skew, beam_ritz's coriolis_matrix) is given as well.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace clyde::blocks::arm::symbolic {

// Where gravity points: along +X0 as in appendix 3 (theta = 0 hangs), or
// along -Y0 as beam_ritz has it (theta = 0 horizontal).
enum class RitzGravity { AlongX0, AlongMinusY0 };

struct RitzSymbols {
  GiNaC::symbol I0{"I0"}, m{"m"}, rho{"rho"}, L{"L"}, EI{"EI"}, g{"g"};
};
// One set shared by every derivation, so that results can be compared.
const RitzSymbols& ritz_symbols();

struct RitzDynamics {
  int n = 0;                     // coordinates: theta = q1 and q2..qn
  std::vector<GiNaC::ex> d;      // D, row-major n x n
  std::vector<GiNaC::ex> h;      // H(i,j) = d2K/dq'_i dq_j (eq. 2-20)
  std::vector<GiNaC::ex> c;      // C = -d(K - P)/dq (eq. 2-21)
  std::vector<GiNaC::ex> h_christoffel;  // sum_k Gamma_ijk q'_k
  std::vector<GiNaC::ex> c_potential;    // dP/dq: C without the centrifugal terms
  GiNaC::ex kinetic, potential;
  const GiNaC::ex& D(int i, int j) const { return d[static_cast<std::size_t>(i * n + j)]; }
  const GiNaC::ex& H(int i, int j) const { return h[static_cast<std::size_t>(i * n + j)]; }
  const GiNaC::ex& Hc(int i, int j) const { return h_christoffel[static_cast<std::size_t>(i * n + j)]; }
};

// The joint variables are joint(k).q, .qd (symbolic_table.hpp) for
// q1 = theta, q2..qn, and joint(1).c, .s stand for cos theta, sin theta, so
// that trig_form.hpp's compact form and emit.hpp's writers apply as they
// are. Throws std::invalid_argument unless 2 <= n <= 12.
RitzDynamics derive_ritz(int n, RitzGravity gravity = RitzGravity::AlongX0);

}  // namespace clyde::blocks::arm::symbolic
