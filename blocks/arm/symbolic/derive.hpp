// tau = M(q) q'' + Q(q, q') of a symbolic chain, derived two ways:
//  - Newton-Euler (thesis eqs. 2-1..2-13): velocities and accelerations
//    outwards, forces and moments inwards, in each link's own frame; M is
//    the coefficient of q'' in tau, Q is tau at q'' = 0.
//  - Lagrange-Euler (eqs. 2-15..2-21): the kinetic energy K(q, q') and the
//    potential P(q); D = d2K/dq'dq' (2-19), H(i,j) = d2K/dq'_i dq_j (2-20,
//    so that d/dt dK/dq'_i = (D q'' + H q')_i), C = -d(K - P)/dq (2-21) plus
//    the joint terms; M = D and Q = H q' + C.
// Results are polynomials in the symbols c_i = cos q_i, s_i = sin q_i, q'_i
// and the table's symbols (joint(i) in symbolic_table.hpp), expanded;
// trig_form.hpp turns them into cosines and sines of sums of angles.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

enum class Method { NewtonEuler, LagrangeEuler };

struct Dynamics {
  int n = 0;
  std::vector<GiNaC::ex> m;  // M, row-major n x n
  std::vector<GiNaC::ex> q;  // Q
  // Lagrange-Euler only: H (row-major) and C, with Q = H q' + C.
  std::vector<GiNaC::ex> h, c;
  const GiNaC::ex& M(int i, int j) const { return m[static_cast<std::size_t>(i * n + j)]; }
};

Dynamics derive(const SymChain& chain, Method method);

// sin^2 q_i -> 1 - cos^2 q_i until no sine is squared: a canonical form, so
// two expressions in c_i, s_i are equal exactly when the difference of their
// reductions expands to 0.
GiNaC::ex reduce_trig(const GiNaC::ex& e, int joints);

}  // namespace clyde::blocks::arm::symbolic
