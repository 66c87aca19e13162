// The solver-independent half of the SUNDIALS integrators: RAII handles for
// SUNDIALS objects, capture of SUNDIALS' messages, and the advance/start/stats
// logic shared by CVODE and ARKODE (they use the same return-flag numbers).
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "interpreter/solvers/integrator.hpp"

namespace clyde::interp::sundials {

// ---- RAII handles: each SUNDIALS C object owned by a unique_ptr ----

struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinearSolver =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree>;

// Solver memory (void* in SUNDIALS) freed by the solver's own XxxFree(void**).
template <void (*Free)(void**)>
struct SolverMemFree {
  void operator()(void* mem) const { Free(&mem); }
};
template <void (*Free)(void**)>
using SolverMem = std::unique_ptr<void, SolverMemFree<Free>>;

Context make_context();
Vector make_vector(int n, SUNContext ctx);

// Return flags shared by CVODE (CV_*) and ARKODE (ARK_*): same numbers.
inline constexpr int kSuccess = 0;
inline constexpr int kTstopReturn = 1;
inline constexpr int kRootReturn = 2;
inline constexpr int kWarning = 99;
inline constexpr int kTooClose = -27;

// ---- The shared integrator logic ----

class SundialsIntegrator : public Integrator {
 public:
  void start(double t0, const double* y0) final;
  StepStatus advance(double tout, double tstop, double& t, double* y) final;
  std::vector<int> root_directions() final;
  SolverStats stats() const final;
  std::string failure() const final;

  // Installed with XxxSetErrHandlerFn (eh_data = this): SUNDIALS would print
  // errors and warnings ("t + h = t on the next step") to stderr otherwise.
  static void on_message(int code, const char* module, const char* function,
                         char* msg, void* self);
  // The CVRhsFn/ARKRhsFn and CVRootFn/ARKRootFn callbacks (user_data = this).
  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* self);
  static int roots_callback(double t, N_Vector y, double* g, void* self);

 protected:
  // Per-run counters, as the solver reports them (reset by every ReInit).
  struct Counters {
    long steps = 0;
    long rhs_evals = 0;
    long error_test_failures = 0;
    long nonlinear_failures = 0;
    double last_step = 0;
    long jacobian_evals = 0;
  };

  SundialsIntegrator(const SolverSettings& settings, OdeProblem& problem,
                     int n_states, int n_roots);

  // Solver hooks. All return a SUNDIALS flag (< 0: error). `y_` is the state
  // vector handed to the solver: it holds y0 for reinit() and receives the
  // solution from solve().
  virtual int reinit(double t0) = 0;
  virtual int set_stop_time(double tstop) = 0;
  virtual int solve(double tout, double& t) = 0;  // normal mode
  virtual int root_info(int* found) = 0;
  virtual double solver_time() const = 0;  // the solver's internal time
  virtual Counters counters() const = 0;
  virtual std::string flag_name(int flag) const = 0;
  // A solver's own wording for a flag, or "" for the shared one.
  virtual std::string wording(int /*flag*/) const { return ""; }
  // How the Newton Jacobians are formed (SolverStats::jacobian).
  virtual std::string jacobian_kind() const { return ""; }

  // A solver that cannot retry a step whose right-hand side failed
  // recoverably (ERKStep) says so here, and advance() retries for it with
  // smaller steps, through the two hooks below.
  virtual bool needs_retries() const { return false; }
  // Like reinit(), but keeping the counters.
  virtual int reset(double t0) { return reinit(t0); }
  virtual int set_max_step(double /*h*/) { return 0; }
  virtual int set_init_step(double /*h*/) { return 0; }  // 0: estimated
  // The smallest step the last retries tried (0: none was tried).
  double retried_step() const { return retried_step_; }
  // Whether `flag` reports a right-hand side that returned > 0 (a NaN or
  // infinite derivative), which a smaller step may avoid.
  bool recoverable(int flag) const;

  // For constructors: a failed set-up call becomes an exception naming the
  // call and carrying SUNDIALS' captured message.
  void check_setup(int flag, const char* call);

  SolverSettings settings_;
  OdeProblem& problem_;
  int n_states_;
  int n_roots_;
  Context ctx_;  // declared first: destroyed after everything using it
  Vector y_;

 private:
  StepStatus fail(std::string what);
  std::string describe(int flag) const;
  int retry(double tout, double tstop, double& tret, int flag);

  bool started_ = false;
  long restarts_ = 0;
  Counters earlier_;  // summed over the runs before the last ReInit
  double t_last_ = 0;  // what advance() last returned (or t0)
  double tout_ = 0;    // of the current advance() call, for messages
  std::vector<double> y_last_;
  std::vector<int> roots_found_;
  bool at_root_ = false;
  std::string first_error_;  // of the current advance() call
  std::string callback_error_;  // from a callback: an exception, a NaN
  int last_rhs_return_ = 0;     // of the right-hand side's last call
  double bad_rhs_t_ = 0;        // time of its last recoverable failure
  double retried_step_ = 0;
  std::string failure_;
};

}  // namespace clyde::interp::sundials
