// What `dyngen ritz N` hands to emit.hpp's writers: the Ritz-Kantorovitch
// link (ritz_derive.hpp) as Lagrange-Euler Dynamics (M = D, Q = H q' + C)
// and a chain that carries only its parameters, with the defaults of the
// beam_ritz block (EI = 50, rho = 1, L = 1, I0 = m = g = 0).
#pragma once

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/ritz_derive.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

Dynamics ritz_as_dynamics(const RitzDynamics& r);

// No links: the writers use a chain's parameters and values alone.
SymChain ritz_parameters();

}  // namespace clyde::blocks::arm::symbolic
