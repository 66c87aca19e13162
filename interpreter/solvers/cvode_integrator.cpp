// CVODE (its API, from the CVODES library, which the engine links for
// cvodes_sensitivity.hpp) behind the Integrator interface: creating and
// configuring the solver (BDF or Adams; Newton with the problem's own
// Jacobian where it offers one, banded and factored by SUNDIALS' band solver where its band is narrow,
// else dense and factored by Eigen (through the half-size Schur complement
// for a second-order system), or with CVODE's difference quotients;
// tolerances, roots) and the hooks the shared SundialsIntegrator logic calls.
#include "interpreter/solvers/cvode_integrator.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <stdexcept>

#include "interpreter/solvers/eigen_dense_solver.hpp"
#include "interpreter/solvers/sundials_integrator.hpp"

namespace clyde::interp {

namespace {

class CvodeIntegrator final : public sundials::SundialsIntegrator {
 public:
  CvodeIntegrator(const SolverSettings& settings, OdeProblem& problem,
                  int n_states, int n_roots)
      : SundialsIntegrator(settings, problem, n_states, n_roots) {
    int lmm = settings.method == Method::Bdf ? CV_BDF : CV_ADAMS;
    mem_.reset(CVodeCreate(lmm, ctx_.get()));
    if (!mem_) throw std::runtime_error("cannot create the CVODE solver");
    void* m = mem_.get();
    // The handler first, so that nothing from the calls below reaches stderr.
    check_setup(CVodeSetErrHandlerFn(m, on_message, this), "CVodeSetErrHandlerFn");
    check_setup(CVodeSetUserData(m, this), "CVodeSetUserData");
    check_setup(CVodeInit(m, rhs_callback, 0.0, y_.get()), "CVodeInit");
    check_setup(CVodeSStolerances(m, settings.rtol, settings.atol),
                "CVodeSStolerances");

    // Newton iteration (CVODE's default nonlinear solver) needs a linear
    // solver; with no Jacobian function CVODE uses difference quotients.
    const JacobianOffer offer =
        settings.problem_jacobian ? problem.jacobian_offer() : JacobianOffer{};
    // Band storage and LU cost n (ml + mu + 1)(2 ml + mu + 1) against the
    // dense n^3 / 3, and the Jacobian ml + mu + 1 directions against n: band
    // is worth it once the band is well under half the matrix.
    band_ = offer.available && 2 * (offer.lower + offer.upper + 1) <= n_states;
    if (band_) {
      lower_ = offer.lower;
      upper_ = offer.upper;
      jacobian_.reset(SUNBandMatrix(n_states, upper_, lower_, ctx_.get()));
      if (!jacobian_) throw std::runtime_error("cannot allocate the Jacobian");
      linear_solver_.reset(SUNLinSol_Band(y_.get(), jacobian_.get(), ctx_.get()));
    } else {
      jacobian_.reset(SUNDenseMatrix(n_states, n_states, ctx_.get()));
      if (!jacobian_) throw std::runtime_error("cannot allocate the Jacobian");
      // With the problem's own Jacobian the second-order solver factors
      // I - gamma J from J itself, its Schur complement where states are
      // positions of velocities (second_order_lu.hpp).
      second_order_ = offer.available && settings.second_order_newton;
      linear_solver_.reset(second_order_
                               ? sundials::make_second_order_solver(n_states, ctx_.get())
                               : sundials::make_eigen_dense_solver(n_states, ctx_.get()));
    }
    if (!linear_solver_) throw std::runtime_error("cannot create the linear solver");
    check_setup(CVodeSetLinearSolver(m, linear_solver_.get(), jacobian_.get()),
                "CVodeSetLinearSolver");
    own_jacobian_ = offer.available;
    if (second_order_)
      check_setup(CVodeSetLinSysFn(m, linear_system_callback), "CVodeSetLinSysFn");
    else if (own_jacobian_)
      check_setup(CVodeSetJacFn(m, jacobian_callback), "CVodeSetJacFn");

    if (settings.jacobian_max_steps > 0)
      check_setup(CVodeSetJacEvalFrequency(m, settings.jacobian_max_steps),
                  "CVodeSetJacEvalFrequency");
    // SUNDIALS reads 0 as "the default, 500"; ours means no limit.
    long max_steps = settings.max_steps > 0 ? settings.max_steps : -1;
    check_setup(CVodeSetMaxNumSteps(m, max_steps), "CVodeSetMaxNumSteps");
    if (settings.step > 0)
      check_setup(CVodeSetMaxStep(m, settings.step), "CVodeSetMaxStep");
    if (n_roots > 0) {
      check_setup(CVodeRootInit(m, n_roots, roots_callback), "CVodeRootInit");
      // After a restart at a root its function is 0 at t0: that is expected,
      // not worth a warning.
      check_setup(CVodeSetNoInactiveRootWarn(m), "CVodeSetNoInactiveRootWarn");
    }
  }

  double current_time() const override {
    double t = 0;
    CVodeGetCurrentTime(mem_.get(), &t);
    return t;
  }
  std::string jacobian_kind() const override {
    std::string layout =
        band_ ? "band (lower " + std::to_string(lower_) + ", upper " + std::to_string(upper_) + ")"
              : "dense";
    if (second_order_) {
      const std::string solved = sundials::describe_eigen_dense_solver(linear_solver_.get());
      if (!solved.empty()) layout += ", " + solved;
    }
    if (!own_jacobian_) return "difference quotients, " + layout;
    const std::string how = problem_.jacobian_method();
    return (how.empty() ? "the problem's own" : how) + ", " + layout;
  }

  double current_step() const override {
    double h = 0;
    CVodeGetCurrentStep(mem_.get(), &h);
    return h;
  }

 private:
  // CVLsJacFn: the problem's df/dy into CVODE's (zeroed) matrix.
  static int jacobian_callback(double t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* self,
                               N_Vector, N_Vector, N_Vector) {
    auto* me = static_cast<CvodeIntegrator*>(self);
    JacobianView view;
    if (me->band_) {
      // Column j's diagonal is at data + j ldim + smu (SM_COLUMN_B).
      const long smu = SUNBandMatrix_StoredUpperBandwidth(J), ldim = SUNBandMatrix_LDim(J);
      view = {SUNBandMatrix_Data(J), smu, ldim - 1, me->lower_, me->upper_};
    } else {
      view = {SUNDenseMatrix_Data(J), 0, SUNDenseMatrix_Rows(J), -1, -1};
    }
    SUNMatZero(J);
    try {
      return me->problem_.jacobian(t, N_VGetArrayPointer(y), view);
    } catch (const std::exception&) {
      return -1;
    }
  }

  // CVLsLinSysFn for the second-order solver: CVODE's matrix keeps df/dy,
  // evaluated again only when CVODE asks (!jok: at a (re)start, after
  // jacobian_max_steps steps, or when Newton failed to converge), and the
  // solver gets gamma to form I - gamma J itself.
  static int linear_system_callback(double t, N_Vector y, N_Vector /*fy*/, SUNMatrix A,
                                    sunbooleantype jok, sunbooleantype* jcur, double gamma,
                                    void* self, N_Vector, N_Vector, N_Vector) {
    auto* me = static_cast<CvodeIntegrator*>(self);
    sundials::set_newton_gamma(me->linear_solver_.get(), gamma);
    if (jok) {
      *jcur = SUNFALSE;
      return 0;
    }
    *jcur = SUNTRUE;
    ++me->jacobians_;
    SUNMatZero(A);
    try {
      return me->problem_.jacobian(
          t, N_VGetArrayPointer(y), {SUNDenseMatrix_Data(A), 0, SUNDenseMatrix_Rows(A), -1, -1});
    } catch (const std::exception&) {
      return -1;
    }
  }

  // ReInit keeps the options, the linear solver and the root functions.
  int reinit(double t0) override {
    jacobians_ = 0;  // banked with CVODE's counters, which ReInit zeroes
    return CVodeReInit(mem_.get(), t0, y_.get());
  }
  int set_stop_time(double tstop) override {
    return CVodeSetStopTime(mem_.get(), tstop);
  }
  int solve(double tout, double& t) override {
    return CVode(mem_.get(), tout, y_.get(), &t, CV_NORMAL);
  }
  int root_info(int* found) override { return CVodeGetRootInfo(mem_.get(), found); }
  double solver_time() const override { return current_time(); }

  Counters counters() const override {
    void* m = mem_.get();
    Counters c;
    long rhs = 0, rhs_jacobian = 0;
    CVodeGetNumSteps(m, &c.steps);
    CVodeGetNumRhsEvals(m, &rhs);
    // The difference-quotient Jacobian calls the right-hand side too.
    CVodeGetNumLinRhsEvals(m, &rhs_jacobian);
    c.rhs_evals = rhs + rhs_jacobian;
    CVodeGetNumErrTestFails(m, &c.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(m, &c.nonlinear_failures);
    CVodeGetLastStep(m, &c.last_step);
    // CVODE counts the Jacobians it asked its own linear-system function for.
    if (second_order_)
      c.jacobian_evals = jacobians_;
    else
      CVodeGetNumJacEvals(m, &c.jacobian_evals);
    return c;
  }

  std::string flag_name(int flag) const override {
    // CVodeGetReturnFlagName returns a malloc'ed string.
    char* name = CVodeGetReturnFlagName(flag);
    std::string s = name ? name : "CV_" + std::to_string(flag);
    std::free(name);
    return s;
  }

  // Declared after the base's context and vector, so destroyed before them;
  // the solver memory goes first, then the linear solver it used.
  bool band_ = false, own_jacobian_ = false, second_order_ = false;
  long jacobians_ = 0;  // by linear_system_callback since the last ReInit
  int lower_ = 0, upper_ = 0;
  sundials::Matrix jacobian_;
  sundials::LinearSolver linear_solver_;
  sundials::SolverMem<CVodeFree> mem_;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode_integrator(const SolverSettings& settings,
                                                  OdeProblem& problem,
                                                  int n_states, int n_roots) {
  if (settings.method != Method::Bdf && settings.method != Method::Adams)
    throw std::invalid_argument("make_cvode_integrator: not a CVODE method");
  return std::make_unique<CvodeIntegrator>(settings, problem, n_states, n_roots);
}

}  // namespace clyde::interp
