// Forward sensitivities by CVODES: y' = f(t, y, p) with s_j = dy/dp_j for
// chosen parameters, s_j' = (df/dy) s_j + df/dp_j, integrated with y and
// error-controlled with it, the solution and the sensitivities returned at
// given times. The sensitivity equations' right-hand side is the problem's
// (SensitivityProblem::sensitivity_rhs: exact, by the run room's AD of the
// tapes); CVODES only integrates. Nothing here knows of models.
//
// The staggered corrector (CV_STAGGERED): the sensitivity equations are
// linear in s_j, so once the state's Newton iteration has converged each
// s_j needs one solve with the Newton matrix I - gamma J already factored,
// and a step the state's error test rejects costs no sensitivity work
// (the simultaneous corrector iterates on all n (1 + np) unknowns at once).
// No root functions: a model with events does not qualify for this path
// (a switch or reset makes the sensitivities jump, which CVODES does not
// apply), so the caller falls back to differences of simulations.
#pragma once

#include <string>
#include <vector>

#include "interpreter/solvers/integrator.hpp"

namespace clyde::interp {

class SensitivityProblem : public OdeProblem {
 public:
  // sdot[j] = (df/dy)(t, y) s[j] + df/dp_j (t, y) for every parameter j,
  // each an array of n_states; returns as rhs().
  virtual int sensitivity_rhs(double t, const double* y, const double* const* s, double* const* sdot) = 0;
  int roots(double, const double*, double*) override { return 0; }
};

struct SensitivitySolution {
  // At times[k]: y (k n + i) and s_j (k np n + j n + i).
  std::vector<double> y, s;
  long steps = 0, rhs_evals = 0, sensitivity_rhs_evals = 0;
  std::string failure;  // "" on success, else what CVODES said, with the time
};

// Integrates from (t0, y0, s0: np arrays of n, one after another) through
// `times` (ascending, none before t0), BDF for Method::Bdf and Adams
// otherwise (both with Newton and the problem's dense Jacobian where it
// offers one), at the settings' tolerances; the sensitivities' absolute
// tolerances are atol / |pbar_j| (CVodeSensEEtolerances: pbar the
// parameters' magnitudes), and they enter the error test (CVodeSetSensErrCon).
SensitivitySolution integrate_sensitivities(const SolverSettings& settings, SensitivityProblem& problem,
                                            int n_states, int n_parameters, const std::vector<double>& pbar,
                                            double t0, const double* y0, const double* s0,
                                            const std::vector<double>& times);

}  // namespace clyde::interp
