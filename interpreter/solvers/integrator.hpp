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
  // Implicit methods: the Newton matrix from the problem's own Jacobian
  // where it offers one (OdeProblem::jacobian_offer), banded where its band
  // is narrow; false: SUNDIALS' dense difference quotients (for comparison).
  bool problem_jacobian = true;
  // Dense Newton matrices: eliminate the states whose derivative depends on
  // one other state only (a mechanical model's positions, q' = v) and factor
  // the half-size Schur complement (second_order_lu.hpp); false: the whole
  // LU (for comparison).
  bool second_order_newton = true;
  // Implicit methods: steps at most between Newton Jacobians (CVODE's msbj;
  // it evaluates one sooner when Newton fails to converge). CVODE's default
  // is 51; a Jacobian costs about one right-hand side a state, and with the
  // factorisation cheap (second_order_newton) refactoring I - gamma J with
  // an older J pays: the 64-part spring beam under bdf ran in 0.65 of the
  // instructions at 200 than at 51, 200 to 300 being the best.
  long jacobian_max_steps = 200;
};

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;            // as counted by the solver
  long error_test_failures = 0;
  long nonlinear_failures = 0;   // Newton / fixed-point convergence failures
  long restarts = 0;             // start() calls after the first
  double last_step = 0;          // size of the last successful step
  long jacobian_evals = 0;       // Newton Jacobians formed (implicit methods)
  // How they were formed and solved: "automatic differentiation of the
  // tapes, dense", "difference quotients, dense, LU of the 65-state Schur
  // complement (65 eliminated)", "" for explicit methods.
  std::string jacobian;
};

// Where OdeProblem::jacobian writes df/dy: entry (i, j) is
// data[offset + i + j * column_stride], for a dense column-major matrix or
// SUNDIALS' band storage. A banded view (lower >= 0) holds only the entries
// with -upper <= i - j <= lower; the others are known to be zero.
struct JacobianView {
  double* data = nullptr;
  long offset = 0, column_stride = 0;
  int lower = -1, upper = -1;  // half-bandwidths; -1: dense
  double& operator()(int i, int j) const { return data[offset + i + j * column_stride]; }
};

// What a problem offers of df/dy: whether it computes it, and its
// half-bandwidths (no entry is non-zero outside them).
struct JacobianOffer {
  bool available = false;
  int lower = 0, upper = 0;
};

// What the integrator solves. Return 0 on success, > 0 for a recoverable
// failure (the solver may retry with a smaller step), < 0 to stop.
class OdeProblem {
 public:
  virtual ~OdeProblem() = default;
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  virtual int roots(double t, const double* y, double* g) = 0;
  // Optional: df/dy at (t, y) into `out`, zeroed by the caller (only the
  // band's entries for a banded view); returns as rhs().
  virtual JacobianOffer jacobian_offer() { return {}; }
  virtual int jacobian(double /*t*/, const double* /*y*/, const JacobianView& /*out*/) { return -1; }
  // How jacobian() computes, for the statistics: "automatic differentiation
  // of the tapes".
  virtual std::string jacobian_method() const { return ""; }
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
