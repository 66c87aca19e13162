// ARKODE's ERKStep behind the Integrator interface: the Butcher tables
// (Dormand-Prince and Fehlberg from ARKODE, classical RK4 and forward Euler
// built here), fixed or adaptive stepping, and the SundialsIntegrator hooks.
//
// Recoverable failures: ERKStep (SUNDIALS 6.4) treats every non-zero return
// of the right-hand side as fatal, a positive one included: the step is not
// retried. A positive return from a stage gives ARK_UNREC_RHSFUNC_ERR, any
// return from the end-of-step evaluation (and a negative one from a stage)
// ARK_RHSFUNC_FAIL. CVODE (bdf, adams) cuts the step and retries itself; for
// the adaptive methods here SundialsIntegrator::advance() retries with
// smaller steps (ERKStepReset, ERKStepSetMaxStep). The fixed-step methods
// keep their step: without an error test, smaller steps that get past a
// place cannot tell a region the long step jumped into from a singularity
// they stepped over (rk4 retried so crosses the pole of x' = 1/(t - 0.5)
// and goes on with x = -5e13).
#include "interpreter/solvers/arkode_integrator.hpp"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>

#include <cstdlib>
#include <stdexcept>

#include "interpreter/solvers/sundials_integrator.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

namespace {

struct TableFree {
  void operator()(ARKodeButcherTable b) const { ARKodeButcherTable_Free(b); }
};
using Table = std::unique_ptr<ARKodeButcherTableMem, TableFree>;

// Classical 4-stage Runge-Kutta, no embedding (fixed step only), written in
// first-same-as-last form: a fifth row that computes the step's result
// y_n + h (k1 + 2 k2 + 2 k3 + k4) / 6 at c = 1. ERKStep (6.4) takes every
// table whose last node is c = 1 (to within ~1e-10) for first-same-as-last
// and reuses the last stage's f as f(t_n+1, y_n+1) (SUNDIALS issue #311).
// With the plain 4-row table that is f(t_n + h, y_n + h k3), and the method
// silently drops to 3rd order (the error ratio on halving h was 8, not 16).
// With the fifth row the reused f is the right one, and the cost stays 4
// evaluations per step.
Table classical_rk4() {
  double c[5] = {0.0, 0.5, 0.5, 1.0, 1.0};
  double A[25] = {0.0,     0.0,     0.0,     0.0,     0.0,  //
                  0.5,     0.0,     0.0,     0.0,     0.0,  //
                  0.0,     0.5,     0.0,     0.0,     0.0,  //
                  0.0,     0.0,     1.0,     0.0,     0.0,  //
                  1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0.0};
  double b[5] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0.0};
  return Table(ARKodeButcherTable_Create(5, 4, 0, c, A, b, nullptr));
}

// Forward Euler, no embedding (fixed step only). Declared as order q = 2, not
// 1: ERKStep gives its Hermite interpolant degree q - 1, and degree 0 is the
// constant (y_old + y_new) / 2, which puts every output time and every root
// inside a step at the wrong place (a root of y - 1 for y' = 1 with h = 0.3
// comes out at t = 0.9). With q = 2 the interpolant is the linear one. In
// fixed-step mode ERKStep uses q for nothing else.
Table forward_euler() {
  double c[1] = {0.0};
  double A[1] = {0.0};
  double b[1] = {1.0};
  return Table(ARKodeButcherTable_Create(1, 2, 0, c, A, b, nullptr));
}

class ArkodeIntegrator final : public sundials::SundialsIntegrator {
 public:
  ArkodeIntegrator(const SolverSettings& settings, OdeProblem& problem,
                   int n_states, int n_roots)
      : SundialsIntegrator(settings, problem, n_states, n_roots) {
    mem_.reset(ERKStepCreate(rhs_callback, 0.0, y_.get(), ctx_.get()));
    if (!mem_) throw std::runtime_error("cannot create the ERKStep solver");
    void* m = mem_.get();
    check_setup(ERKStepSetErrHandlerFn(m, on_message, this),
                "ERKStepSetErrHandlerFn");
    check_setup(ERKStepSetUserData(m, this), "ERKStepSetUserData");

    if (is_fixed_step(settings.method)) {
      if (!(settings.step > 0))
        throw std::invalid_argument(std::string(method_name(settings.method)) +
                                    " needs a step size > 0");
      Table table = settings.method == Method::Rk4 ? classical_rk4()
                                                   : forward_euler();
      if (!table) throw std::runtime_error("cannot create a Butcher table");
      // ERKStepSetTable copies the table; ours is freed on leaving scope.
      check_setup(ERKStepSetTable(m, table.get()), "ERKStepSetTable");
      check_setup(ERKStepSetFixedStep(m, settings.step), "ERKStepSetFixedStep");
    } else {
      ARKODE_ERKTableID id = settings.method == Method::Dopri45
                                 ? ARKODE_DORMAND_PRINCE_7_4_5
                                 : ARKODE_FEHLBERG_6_4_5;
      check_setup(ERKStepSetTableNum(m, id), "ERKStepSetTableNum");
      if (settings.step > 0)
        check_setup(ERKStepSetMaxStep(m, settings.step), "ERKStepSetMaxStep");
    }
    // Fixed-step runs do not use the tolerances; set them anyway so that
    // invalid ones are reported the same way for every method.
    check_setup(ERKStepSStolerances(m, settings.rtol, settings.atol),
                "ERKStepSStolerances");
    long max_steps = settings.max_steps > 0 ? settings.max_steps : -1;
    check_setup(ERKStepSetMaxNumSteps(m, max_steps), "ERKStepSetMaxNumSteps");
    if (n_roots > 0) {
      // Root finding works on the interpolant, so with fixed steps too.
      check_setup(ERKStepRootInit(m, n_roots, roots_callback), "ERKStepRootInit");
      check_setup(ERKStepSetNoInactiveRootWarn(m), "ERKStepSetNoInactiveRootWarn");
    }
  }

  double current_time() const override {
    double t = 0;
    ERKStepGetCurrentTime(mem_.get(), &t);
    return t;
  }
  double current_step() const override {
    double h = 0;
    ERKStepGetCurrentStep(mem_.get(), &h);
    return h;
  }

 private:
  // ReInit keeps the table, fixed step, tolerances and root functions.
  int reinit(double t0) override {
    return ERKStepReInit(mem_.get(), rhs_callback, t0, y_.get());
  }
  int set_stop_time(double tstop) override {
    return ERKStepSetStopTime(mem_.get(), tstop);
  }
  int solve(double tout, double& t) override {
    return ERKStepEvolve(mem_.get(), tout, y_.get(), &t, ARK_NORMAL);
  }
  int root_info(int* found) override { return ERKStepGetRootInfo(mem_.get(), found); }
  double solver_time() const override { return current_time(); }

  Counters counters() const override {
    void* m = mem_.get();
    Counters c;
    ERKStepGetNumSteps(m, &c.steps);
    ERKStepGetNumRhsEvals(m, &c.rhs_evals);
    ERKStepGetNumErrTestFails(m, &c.error_test_failures);
    ERKStepGetLastStep(m, &c.last_step);
    return c;  // explicit: no nonlinear solver, no convergence failures
  }

  std::string flag_name(int flag) const override {
    char* name = ERKStepGetReturnFlagName(flag);  // malloc'ed
    std::string s = name ? name : "ARK_" + std::to_string(flag);
    std::free(name);
    return s;
  }

  std::string wording(int flag) const override {
    if (!recoverable(flag)) return "";
    if (retried_step() > 0)
      return "the right-hand side failed recoverably, also with steps down to " +
             format_number(retried_step(), 10);
    if (is_fixed_step(settings_.method))
      return "the right-hand side failed recoverably, and a fixed-step method keeps its step";
    return "the right-hand side failed recoverably";
  }

  bool needs_retries() const override { return !is_fixed_step(settings_.method); }
  int reset(double t0) override { return ERKStepReset(mem_.get(), t0, y_.get()); }
  int set_max_step(double h) override { return ERKStepSetMaxStep(mem_.get(), h); }
  int set_init_step(double h) override { return ERKStepSetInitStep(mem_.get(), h); }

  sundials::SolverMem<ERKStepFree> mem_;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode_integrator(const SolverSettings& settings,
                                                   OdeProblem& problem,
                                                   int n_states, int n_roots) {
  switch (settings.method) {
    case Method::Dopri45:
    case Method::Rkf45:
    case Method::Rk4:
    case Method::Euler:
      return std::make_unique<ArkodeIntegrator>(settings, problem, n_states,
                                                n_roots);
    default:
      throw std::invalid_argument("make_arkode_integrator: not an ARKODE method");
  }
}

}  // namespace clyde::interp
