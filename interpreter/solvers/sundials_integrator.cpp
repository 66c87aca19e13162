// The solver-independent half of the SUNDIALS integrators: advance() with its
// stop-time and root handling, statistics over restarts, and turning SUNDIALS
// return flags and captured messages into one readable sentence.
#include "interpreter/solvers/sundials_integrator.hpp"

#include "interpreter/text/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>

namespace clyde::interp::sundials {

namespace {

std::string number(double x) { return format_number(x, kMessageDigits); }

// SUNDIALS messages end with a full stop; our sentences add their own.
std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '.' || s.back() == ' ' || s.back() == '\n'))
    s.pop_back();
  return s;
}

}  // namespace

Context make_context() {
  SUNContext raw = nullptr;
  if (SUNContext_Create(nullptr, &raw) != 0 || raw == nullptr)
    throw std::runtime_error("cannot create a SUNDIALS context");
  return Context(raw);
}

Vector make_vector(int n, SUNContext ctx) {
  Vector v(N_VNew_Serial(n, ctx));
  if (!v) throw std::runtime_error("cannot allocate a SUNDIALS vector");
  return v;
}

SundialsIntegrator::SundialsIntegrator(const SolverSettings& settings,
                                       OdeProblem& problem, int n_states,
                                       int n_roots)
    : settings_(settings),
      problem_(problem),
      n_states_(n_states),
      n_roots_(n_roots),
      ctx_(make_context()),
      y_(make_vector(n_states, ctx_.get())),
      y_last_(n_states, 0.0),
      roots_found_(n_roots, 0) {
  // The solvers are created at t = 0 from y = 0; start() re-initialises them
  // from the real initial state (CVodeInit/ERKStepCreate evaluate nothing).
  N_VConst(0.0, y_.get());
}

void SundialsIntegrator::on_message(int code, const char* /*module*/,
                                    const char* /*function*/, char* msg,
                                    void* self) {
  auto* me = static_cast<SundialsIntegrator*>(self);
  // Warnings (t + h = t, ...) are dropped: the solver copes, and the
  // interface has no channel for them. The first error of a call is kept:
  // the later ones repeat it from outer layers of the solver.
  if (code == kWarning || msg == nullptr) return;
  if (me->first_error_.empty()) me->first_error_ = msg;
}

int SundialsIntegrator::rhs_callback(double t, N_Vector y, N_Vector ydot,
                                     void* self) {
  auto* me = static_cast<SundialsIntegrator*>(self);
  // An exception must not unwind through SUNDIALS' C frames.
  try {
    double* d = N_VGetArrayPointer(ydot);
    int flag = me->problem_.rhs(t, N_VGetArrayPointer(y), d);
    me->last_rhs_return_ = flag;
    if (flag > 0) me->bad_rhs_t_ = t;
    if (flag != 0) return flag;
    // A NaN or infinite derivative is a failure, and a recoverable one: it
    // usually comes from a step that overshot into where the model is
    // undefined (sqrt of a negative, ...). CVODE retries with a smaller step;
    // ERKStep stops. Without this the fixed-step methods would carry the NaN
    // on silently, and the adaptive ones would shrink the step to nothing.
    for (int i = 0; i < me->n_states_; ++i) {
      if (!std::isfinite(d[i])) {
        if (me->callback_error_.empty())
          me->callback_error_ = "the derivative of state " + std::to_string(i + 1) +
                                " was " + number(d[i]) + " at t = " + number(t);
        me->last_rhs_return_ = 1;
        me->bad_rhs_t_ = t;
        return 1;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    me->callback_error_ = std::string("the right-hand side threw: ") + e.what();
  } catch (...) {
    me->callback_error_ = "the right-hand side threw an exception";
  }
  me->last_rhs_return_ = -1;
  return -1;
}

int SundialsIntegrator::roots_callback(double t, N_Vector y, double* g,
                                       void* self) {
  auto* me = static_cast<SundialsIntegrator*>(self);
  try {
    return me->problem_.roots(t, N_VGetArrayPointer(y), g);
  } catch (const std::exception& e) {
    me->callback_error_ = std::string("a root function threw: ") + e.what();
  } catch (...) {
    me->callback_error_ = "a root function threw an exception";
  }
  return -1;
}

void SundialsIntegrator::check_setup(int flag, const char* call) {
  if (flag >= 0) return;
  std::string what = std::string(call) + " failed (" + flag_name(flag) + ")";
  if (!first_error_.empty()) what += ": " + trimmed(first_error_);
  throw std::invalid_argument(what);
}

void SundialsIntegrator::start(double t0, const double* y0) {
  first_error_.clear();
  callback_error_.clear();
  if (started_) {
    // ReInit zeroes the solver's counters: bank them first.
    Counters now = counters();
    earlier_.steps += now.steps;
    earlier_.rhs_evals += now.rhs_evals;
    earlier_.error_test_failures += now.error_test_failures;
    earlier_.nonlinear_failures += now.nonlinear_failures;
    earlier_.jacobian_evals += now.jacobian_evals;
    if (now.steps > 0) earlier_.last_step = now.last_step;
    ++restarts_;
  }
  std::copy(y0, y0 + n_states_, N_VGetArrayPointer(y_.get()));
  check_setup(reinit(t0), "re-initialising the solver");
  started_ = true;
  t_last_ = t0;
  std::copy(y0, y0 + n_states_, y_last_.begin());
  at_root_ = false;
  failure_.clear();
}

StepStatus SundialsIntegrator::advance(double tout, double tstop, double& t,
                                       double* y) {
  if (!started_) throw std::logic_error("Integrator::advance() before start()");
  first_error_.clear();
  callback_error_.clear();
  failure_.clear();
  at_root_ = false;
  tout_ = tout;
  retried_step_ = 0;
  auto give_last = [&] {
    t = t_last_;
    std::copy(y_last_.begin(), y_last_.end(), y);
  };

  if (!(tstop >= tout)) {
    give_last();
    return fail("tstop = " + number(tstop) + " lies before tout = " +
                number(tout));
  }
  if (tout < t_last_) {
    give_last();
    return fail("tout = " + number(tout) + " lies before the current time " +
                number(t_last_));
  }
  if (tout == t_last_) {
    // Nothing to integrate (the solvers would refuse: "tout too close to t0").
    give_last();
    return tout == tstop ? StepStatus::Stopped : StepStatus::Reached;
  }

  // The solver may already have stepped past tstop, when an earlier call
  // allowed a later stop time and the result was interpolated back to its
  // tout. The solvers refuse a stop time behind them; none is needed then,
  // since tout <= tstop lies inside the last step and the answer (or a root
  // found before it) comes from interpolation without stepping.
  if (tstop >= solver_time()) {
    int flag = set_stop_time(tstop);
    if (flag < 0) {
      give_last();
      return fail(describe(flag));
    }
  }

  double tret = t_last_;
  int flag = solve(tout, tret);
  if (flag < 0 && recoverable(flag) && needs_retries()) flag = retry(tout, tstop, tret, flag);
  const double* sol = N_VGetArrayPointer(y_.get());
  auto deliver = [&](double at, const double* state, StepStatus status) {
    t = t_last_ = at;
    std::copy(state, state + n_states_, y);
    std::copy(state, state + n_states_, y_last_.begin());
    return status;
  };
  auto reached_or_stopped = [&] {
    return tout == tstop ? StepStatus::Stopped : StepStatus::Reached;
  };

  switch (flag) {
    case kSuccess:
      // Normal mode returns exactly tout (interpolated if it stepped past).
      return deliver(tout, sol, reached_or_stopped());
    case kTstopReturn: {
      // The solvers return tstop itself; make sure, and absorb a roundoff
      // difference should a version return its internal time instead.
      double slack = 64 * std::numeric_limits<double>::epsilon() *
                     std::max({std::abs(tstop), std::abs(current_step()), 1.0});
      if (std::abs(tret - tstop) > slack) {
        deliver(tret, sol, StepStatus::Failed);
        return fail("the solver stopped at t = " + number(tret) +
                    " instead of the stop time " + number(tstop));
      }
      return deliver(tstop, sol, StepStatus::Stopped);
    }
    case kRootReturn:
      at_root_ = true;
      if (root_info(roots_found_.data()) < 0)
        std::fill(roots_found_.begin(), roots_found_.end(), 0);
      return deliver(tret, sol, StepStatus::Root);
    case kTooClose: {
      // Right after a (re)start the solvers refuse a tout within a few ulps
      // of t0; a simulator meets that when a root lands next to an output
      // time. The state cannot change measurably over such a span: keep it.
      // The solver stays at t0 and integrates from there on the next call.
      std::vector<double> kept = y_last_;
      return deliver(tout, kept.data(), reached_or_stopped());
    }
    default:
      if (flag < 0) {
        deliver(tret, sol, StepStatus::Failed);
        return fail(describe(flag));
      }
      // No other non-negative flag is documented for CVode/ERKStepEvolve.
      return deliver(tout, sol, reached_or_stopped());
  }
}

// A right-hand side that returned > 0 (a NaN or infinite derivative): a
// smaller step may avoid it. ERKStep reports a stage's as
// ARK_UNREC_RHSFUNC_ERR and the end-of-step evaluation's as ARK_RHSFUNC_FAIL.
bool SundialsIntegrator::recoverable(int flag) const {
  return last_rhs_return_ > 0 && (flag == -11 || flag == -8);
}

// What CVODE does itself: after a recoverable failure, go back to the last
// point handed out (ERKStep tells neither the time nor the state of its last
// good step), or to the end of the last place crossed, and cross the place with steps of at most half the failed one
// (a quarter, ... while it fails there again), then go on with the usual
// steps. Bounded: kMaxHalvings tries at one place, each of at most
// kRetrySteps steps (and a twentieth of max_steps, which a try must not
// exhaust: the failure reported is then still the one at the place).
int SundialsIntegrator::retry(double tout, double tstop, double& tret, int flag) {
  constexpr int kMaxHalvings = 10, kMaxTries = 50;
  const double retry_steps =
      std::min(2000.0, settings_.max_steps > 0 ? settings_.max_steps / 20.0 : 2000.0);
  const double usual = settings_.step > 0 ? settings_.step : 0;
  // The step that failed; when the solver reports none (the initial step's
  // estimate failed, or the end-of-step evaluation), the last good one, or
  // the distance to where the right-hand side failed.
  auto failed_step = [&] {
    double h = std::abs(current_step());
    if (!(h > 0)) h = std::abs(counters().last_step);
    if (!(h > 0)) h = std::abs(bad_rhs_t_ - solver_time());
    return h;
  };
  auto past = [&](double h) { return std::max(solver_time(), bad_rhs_t_) + h; };
  double limit = failed_step();
  double reach = past(limit);  // past where the failed step went
  // Where a try starts: the last point handed out, later the end of the
  // last crossing.
  double t_from = t_last_;
  std::vector<double> y_from = y_last_;
  for (int halvings = 0, tries = 0;
       halvings < kMaxHalvings && tries < kMaxTries && flag < 0 && recoverable(flag);
       ++halvings, ++tries) {
    limit /= 2;
    if (!(limit > 0) || !((reach - t_from) / limit <= retry_steps)) break;
    std::copy(y_from.begin(), y_from.end(), N_VGetArrayPointer(y_.get()));
    if (set_init_step(limit) < 0 || reset(t_from) < 0 || set_max_step(limit) < 0) break;
    retried_step_ = limit;
    const double stop = std::min(reach, tstop);
    if (set_stop_time(stop) < 0) break;
    flag = solve(tout, tret);
    if (flag == kTstopReturn && stop < tstop) {
      // Across: the usual steps again, up to the real stop time.
      t_from = tret;
      const double* y = N_VGetArrayPointer(y_.get());
      std::copy(y, y + n_states_, y_from.begin());
      if (set_max_step(usual) < 0 || set_stop_time(tstop) < 0) break;
      flag = solve(tout, tret);
      if (flag < 0 && recoverable(flag) && solver_time() > reach) {
        // A new place further on: halve again from the step that failed there.
        limit = failed_step();
        reach = past(limit);
        halvings = -1;
      }
    }
  }
  set_max_step(usual);
  set_init_step(0);  // estimated again at the next start
  return flag;
}

StepStatus SundialsIntegrator::fail(std::string what) {
  failure_ = std::move(what);
  return StepStatus::Failed;
}

std::vector<int> SundialsIntegrator::root_directions() {
  if (!at_root_) return std::vector<int>(n_roots_, 0);
  return roots_found_;
}

SolverStats SundialsIntegrator::stats() const {
  SolverStats s;
  Counters now = started_ ? counters() : Counters{};
  s.steps = earlier_.steps + now.steps;
  s.rhs_evals = earlier_.rhs_evals + now.rhs_evals;
  s.error_test_failures = earlier_.error_test_failures + now.error_test_failures;
  s.nonlinear_failures = earlier_.nonlinear_failures + now.nonlinear_failures;
  s.jacobian_evals = earlier_.jacobian_evals + now.jacobian_evals;
  s.jacobian = jacobian_kind();
  s.restarts = restarts_;
  s.last_step = now.steps > 0 ? now.last_step : earlier_.last_step;
  return s;
}

std::string SundialsIntegrator::failure() const { return failure_; }

std::string SundialsIntegrator::describe(int flag) const {
  // The flags below have the same number and meaning in CVODE and ARKODE.
  std::string what;
  switch (flag) {
    case -1:  // CV_TOO_MUCH_WORK
      what = "the solver took " + std::to_string(settings_.max_steps) +
             " steps without reaching t = " + number(tout_);
      break;
    case -2:  // CV_TOO_MUCH_ACC
      what = "the solver could not satisfy the tolerances (too small for the "
             "machine precision)";
      break;
    case -3:  // CV_ERR_FAILURE
      what = "the error test failed repeatedly or with the minimum step";
      break;
    case -4:  // CV_CONV_FAILURE
      what = "the corrector failed to converge repeatedly or with the minimum "
             "step";
      break;
    case -5:  // CV_LINIT_FAIL
      what = "the linear solver failed to initialise";
      break;
    case -6:  // CV_LSETUP_FAIL
      what = "the linear solver setup (Jacobian factorisation) failed "
             "unrecoverably";
      break;
    case -7:  // CV_LSOLVE_FAIL
      what = "the linear solve failed unrecoverably";
      break;
    case -8:  // CV_RHSFUNC_FAIL
      what = "the right-hand side failed unrecoverably";
      break;
    case -9:  // CV_FIRST_RHSFUNC_ERR
      what = "the right-hand side failed at its first call";
      break;
    case -10:  // CV_REPTD_RHSFUNC_ERR
      what = "the right-hand side failed repeatedly (recoverable failures)";
      break;
    case -11:  // CV_UNREC_RHSFUNC_ERR
      what = "the right-hand side failed recoverably and the solver could not "
             "recover";
      break;
    case -12:  // CV_RTFUNC_FAIL
      what = "a root function failed";
      break;
    case -27:  // CV_TOO_CLOSE
      what = "tout = " + number(tout_) + " is too close to the start to begin";
      break;
    default:
      what = first_error_.empty() ? "the solver failed"
                                  : "the solver said: " + trimmed(first_error_);
      break;
  }
  if (std::string own = wording(flag); !own.empty()) what = own;
  if (!callback_error_.empty()) what += "; " + callback_error_;
  // The caller reports the time (current_time()) and step itself.
  return what + " (" + flag_name(flag) + ")";
}

}  // namespace clyde::interp::sundials
