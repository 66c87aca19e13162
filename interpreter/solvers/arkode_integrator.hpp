// ARKODE's explicit Runge-Kutta stepper (ERKStep) behind the Integrator
// interface: adaptive `dopri45` and `rkf45`, fixed-step `rk4` and `euler`.
#pragma once

#include <memory>

#include "interpreter/solvers/integrator.hpp"

namespace clyde::interp {

// settings.method must be Dopri45, Rkf45, Rk4 or Euler; the fixed-step ones
// need settings.step > 0.
std::unique_ptr<Integrator> make_arkode_integrator(const SolverSettings& settings,
                                                   OdeProblem& problem,
                                                   int n_states, int n_roots);

}  // namespace clyde::interp
