// The Ritz link in the writers' shape (ritz_emit.hpp).
#include "blocks/arm/symbolic/ritz_emit.hpp"

namespace clyde::blocks::arm::symbolic {

Dynamics ritz_as_dynamics(const RitzDynamics& r) {
  Dynamics d;
  d.n = r.n;
  d.m = r.d;
  d.h = r.h;
  d.c = r.c;
  for (int i = 0; i < r.n; ++i) {
    GiNaC::ex qi = r.c[static_cast<std::size_t>(i)];
    for (int j = 0; j < r.n; ++j) qi += r.H(i, j) * joint(j + 1).qd;
    d.q.push_back(qi.expand());
  }
  return d;
}

SymChain ritz_parameters() {
  const RitzSymbols& s = ritz_symbols();
  SymChain ch;
  ch.parameters = {s.I0, s.m, s.rho, s.L, s.EI, s.g};
  ch.values = {{"I0", 0}, {"m", 0}, {"rho", 1}, {"L", 1}, {"EI", 50}, {"g", 0}};
  return ch;
}

}  // namespace clyde::blocks::arm::symbolic
