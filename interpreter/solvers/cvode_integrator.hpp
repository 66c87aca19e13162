// CVODE behind the Integrator interface: `bdf` (stiff) and `adams`
// (non-stiff), both with Newton iteration on a dense difference-quotient
// Jacobian.
#pragma once

#include <memory>

#include "interpreter/solvers/integrator.hpp"

namespace clyde::interp {

// settings.method must be Method::Bdf or Method::Adams.
std::unique_ptr<Integrator> make_cvode_integrator(const SolverSettings& settings,
                                                  OdeProblem& problem,
                                                  int n_states, int n_roots);

}  // namespace clyde::interp
