// CVODES with forward sensitivities: set-up, the callbacks into the
// problem, and the march through the requested times.
#include "interpreter/solvers/cvodes_sensitivity.hpp"

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "interpreter/solvers/sundials_integrator.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::interp {
namespace {

struct VectorArrayFree {
  int count = 0;
  void operator()(N_Vector* v) const { N_VDestroyVectorArray(v, count); }
};
using VectorArray = std::unique_ptr<N_Vector, VectorArrayFree>;

struct Solver {
  SensitivityProblem& problem;
  int n = 0, np = 0;
  std::string message;  // CVODES' first error message
  std::vector<const double*> s_in;
  std::vector<double*> s_out;

  static void on_message(int code, const char*, const char*, char* msg, void* self) {
    auto* me = static_cast<Solver*>(self);
    if (code == sundials::kWarning || msg == nullptr) return;
    if (me->message.empty()) me->message = msg;
  }
  static int rhs(double t, N_Vector y, N_Vector ydot, void* self) {
    try {
      return static_cast<Solver*>(self)->problem.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    } catch (const std::exception&) {
      return -1;
    }
  }
  static int jacobian(double t, N_Vector y, N_Vector, SUNMatrix J, void* self, N_Vector, N_Vector, N_Vector) {
    SUNMatZero(J);
    try {
      return static_cast<Solver*>(self)->problem.jacobian(
          t, N_VGetArrayPointer(y), {SUNDenseMatrix_Data(J), 0, SUNDenseMatrix_Rows(J), -1, -1});
    } catch (const std::exception&) {
      return -1;
    }
  }
  // CVSensRhsFn: every s_j at once, so the problem can take several
  // directions in one pass.
  static int sensitivities(int ns, double t, N_Vector y, N_Vector, N_Vector* ys, N_Vector* ysdot, void* self,
                           N_Vector, N_Vector) {
    auto* me = static_cast<Solver*>(self);
    for (int j = 0; j < ns; ++j) {
      me->s_in[static_cast<size_t>(j)] = N_VGetArrayPointer(ys[j]);
      me->s_out[static_cast<size_t>(j)] = N_VGetArrayPointer(ysdot[j]);
    }
    try {
      return me->problem.sensitivity_rhs(t, N_VGetArrayPointer(y), me->s_in.data(), me->s_out.data());
    } catch (const std::exception&) {
      return -1;
    }
  }
};

std::string flag_text(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "CV_" + std::to_string(flag);
  std::free(name);
  return s;
}

}  // namespace

SensitivitySolution integrate_sensitivities(const SolverSettings& settings, SensitivityProblem& problem,
                                            int n_states, int n_parameters, const std::vector<double>& pbar,
                                            double t0, const double* y0, const double* s0,
                                            const std::vector<double>& times) {
  SensitivitySolution out;
  const size_t n = static_cast<size_t>(n_states), np = static_cast<size_t>(n_parameters);
  Solver me{problem, n_states, n_parameters, "", std::vector<const double*>(np), std::vector<double*>(np)};
  sundials::Context ctx = sundials::make_context();
  sundials::Vector y = sundials::make_vector(n_states, ctx.get());
  std::copy(y0, y0 + n, N_VGetArrayPointer(y.get()));
  VectorArray ys(N_VCloneVectorArray(n_parameters, y.get()), VectorArrayFree{n_parameters});
  if (!ys) {
    out.failure = "cannot allocate the sensitivities";
    return out;
  }
  for (size_t j = 0; j < np; ++j) std::copy(s0 + j * n, s0 + (j + 1) * n, N_VGetArrayPointer(ys.get()[j]));
  sundials::SolverMem<CVodeFree> mem(CVodeCreate(settings.method == Method::Bdf ? CV_BDF : CV_ADAMS, ctx.get()));
  if (!mem) {
    out.failure = "cannot create the CVODES solver";
    return out;
  }
  void* m = mem.get();
  sundials::Matrix J(SUNDenseMatrix(n_states, n_states, ctx.get()));
  sundials::LinearSolver ls(J ? SUNLinSol_Dense(y.get(), J.get(), ctx.get()) : nullptr);
  std::vector<double> p(pbar);
  for (double& v : p) v = std::abs(v) > 0 ? std::abs(v) : 1;
  auto setup = [&](int flag, const char* call) {
    if (flag < 0 && out.failure.empty())
      out.failure = std::string(call) + " failed: " + (me.message.empty() ? flag_text(flag) : me.message);
    return flag >= 0;
  };
  const bool own_jacobian = settings.problem_jacobian && problem.jacobian_offer().available;
  const double t_last = times.empty() ? t0 : times.back();
  const long max_steps = settings.max_steps > 0 ? settings.max_steps : -1;
  if (!ls) out.failure = "cannot create the linear solver";
  if (!out.failure.empty() || !setup(CVodeSetErrHandlerFn(m, Solver::on_message, &me), "CVodeSetErrHandlerFn") ||
      !setup(CVodeSetUserData(m, &me), "CVodeSetUserData") ||
      !setup(CVodeInit(m, Solver::rhs, t0, y.get()), "CVodeInit") ||
      !setup(CVodeSStolerances(m, settings.rtol, settings.atol), "CVodeSStolerances") ||
      !setup(CVodeSetLinearSolver(m, ls.get(), J.get()), "CVodeSetLinearSolver") ||
      (own_jacobian && !setup(CVodeSetJacFn(m, Solver::jacobian), "CVodeSetJacFn")) ||
      !setup(CVodeSetMaxNumSteps(m, max_steps), "CVodeSetMaxNumSteps") ||
      (settings.step > 0 && !is_fixed_step(settings.method) &&
       !setup(CVodeSetMaxStep(m, settings.step), "CVodeSetMaxStep")) ||
      !setup(CVodeSensInit(m, n_parameters, CV_STAGGERED, Solver::sensitivities, ys.get()), "CVodeSensInit") ||
      !setup(CVodeSensEEtolerances(m), "CVodeSensEEtolerances") ||
      !setup(CVodeSetSensParams(m, nullptr, p.data(), nullptr), "CVodeSetSensParams") ||
      !setup(CVodeSetSensErrCon(m, SUNTRUE), "CVodeSetSensErrCon") ||
      (t_last > t0 && !setup(CVodeSetStopTime(m, t_last), "CVodeSetStopTime")))
    return out;

  out.y.reserve(times.size() * n);
  out.s.reserve(times.size() * n * np);
  double t = t0;
  auto keep = [&] {
    const double* yv = N_VGetArrayPointer(y.get());
    out.y.insert(out.y.end(), yv, yv + n);
    for (size_t j = 0; j < np; ++j) {
      const double* sv = N_VGetArrayPointer(ys.get()[j]);
      out.s.insert(out.s.end(), sv, sv + n);
    }
  };
  for (double tout : times) {
    // A time the solver has reached already (the start, a repeated point)
    // takes the values there.
    if (tout > t) {
      const int flag = CVode(m, tout, y.get(), &t, CV_NORMAL);
      if (flag < 0) {
        double tc = t;
        CVodeGetCurrentTime(m, &tc);
        out.failure = "CVODES stopped at t = " + format_number(tc, kMessageDigits) + ": " +
                      (me.message.empty() ? std::string("failed") : me.message) + " (" + flag_text(flag) + ")";
        break;
      }
      const int sflag = CVodeGetSens(m, &t, ys.get());
      if (sflag < 0) {
        out.failure = "CVodeGetSens failed (" + flag_text(sflag) + ")";
        break;
      }
    }
    keep();
  }
  CVodeGetNumSteps(m, &out.steps);
  CVodeGetNumRhsEvals(m, &out.rhs_evals);
  CVodeGetSensNumRhsEvals(m, &out.sensitivity_rhs_evals);
  return out;
}

}  // namespace clyde::interp
