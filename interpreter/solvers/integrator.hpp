// Numerical integration of y' = f(t, y) with root functions g(t, y): the
// SUNDIALS solvers (CVODE BDF/Adams, ARKODE explicit Runge-Kutta) behind one
// small interface, so the simulator never touches SUNDIALS itself.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

enum class Method { Dopri45, Rkf45, Adams, Bdf, Rk4, Euler };

// `algor` names: dopri45 rkf45 adams bdf rk4 euler (case-insensitive).
std::optional<Method> method_from_name(std::string_view name);
std::string_view method_name(Method m);
bool is_fixed_step(Method m);
std::vector<std::string_view> method_names();

// Solver settings are a plain struct with defaults (as Drake's SimulatorConfig).
struct SolverSettings {
  Method method = Method::Dopri45;
  double rtol = 1e-6;
  double atol = 1e-6;
  // Fixed-step methods: the step (0 picks 1/1000 of the interval's length,
  // decided by the caller). Variable-step methods: the largest step allowed
  // (0: unlimited).
  double step = 0;
  long max_steps = 1000000;  // per call of advance()
};

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;            // as counted by the solver
  long error_test_failures = 0;
  long nonlinear_failures = 0;   // Newton / fixed-point convergence failures
  long restarts = 0;             // start() calls after the first
  double last_step = 0;          // size of the last successful step
};

// What the integrator solves. Return 0 on success, > 0 for a recoverable
// failure (the solver may retry with a smaller step), < 0 to stop.
class OdeProblem {
 public:
  virtual ~OdeProblem() = default;
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  virtual int roots(double t, const double* y, double* g) = 0;
};

enum class StepStatus {
  Reached,  // t == tout (interpolated when the solver stepped past it)
  Stopped,  // t == tstop exactly
  Root,     // a root function changed sign at t (< tout)
  Failed,   // see failure()
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  // n_states >= 1. n_roots >= 0.
  static std::unique_ptr<Integrator> create(const SolverSettings& settings,
                                            OdeProblem& problem, int n_states,
                                            int n_roots);

  // (Re)starts the integration at t0 from y0; a restart forgets the step
  // history (needed after every discontinuity) but keeps the statistics.
  virtual void start(double t0, const double* y0) = 0;

  // Advances towards tout, never past tstop (tstop >= tout). On return `t`
  // is the time reached and `y` the solution there.
  virtual StepStatus advance(double tout, double tstop, double& t, double* y) = 0;

  // After StepStatus::Root: for each root function +1 if it rose through
  // zero, -1 if it fell, 0 if it did not cross.
  virtual std::vector<int> root_directions() = 0;

  // Statistics accumulated since create(), over all restarts.
  virtual SolverStats stats() const = 0;

  // After StepStatus::Failed: what the solver said, in one sentence,
  // e.g. "the error test failed repeatedly (CV_ERR_FAILURE)".
  virtual std::string failure() const = 0;

  // Time and step size the solver was at (for failure reports).
  virtual double current_time() const = 0;
  virtual double current_step() const = 0;
};

}  // namespace clyde::interp
