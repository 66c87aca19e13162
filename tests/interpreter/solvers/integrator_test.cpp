// Tests of the numerical-integration layer (interpreter/integrator.hpp):
// accuracy and order of every method against analytic solutions, roots, exact
// stop times, restarts, failures (silent on stderr), stiffness.
#include "interpreter/solvers/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace clyde::interp {
namespace {

// ---- problems ----

// y' = -k y, y(0) = 1.
struct Decay : OdeProblem {
  double k;
  explicit Decay(double k_) : k(k_) {}
  int rhs(double, const double* y, double* ydot) override {
    ydot[0] = -k * y[0];
    return 0;
  }
  int roots(double, const double*, double*) override { return 0; }
  double exact(double t) const { return std::exp(-k * t); }
};

// y1' = y2, y2' = -y1, y(0) = (1, 0): y1 = cos t, y2 = -sin t.
struct Oscillator : OdeProblem {
  int rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    return 0;
  }
  int roots(double, const double*, double*) override { return 0; }
};

// y' = 1 with the root function g = sign * (y - level).
struct Ramp : OdeProblem {
  double level = 1;
  double sign = 1;
  int rhs(double, const double*, double* ydot) override {
    ydot[0] = 1;
    return 0;
  }
  int roots(double, const double* y, double* g) override {
    g[0] = sign * (y[0] - level);
    return 0;
  }
};

// y' = -y until t > 0.5, then the right-hand side fails in the chosen way.
struct Breaking : OdeProblem {
  enum Mode { Recoverable, Fatal, NotANumber, Throws } mode;
  explicit Breaking(Mode m) : mode(m) {}
  int rhs(double t, const double* y, double* ydot) override {
    ydot[0] = -y[0];
    if (t <= 0.5) return 0;
    switch (mode) {
      case Recoverable: return 1;
      case Fatal: return -1;
      case NotANumber: ydot[0] = std::numeric_limits<double>::quiet_NaN(); return 0;
      case Throws: throw std::runtime_error("boom");
    }
    return 0;
  }
  int roots(double, const double*, double*) override { return 0; }
};

// y' = -1e6 (y - cos t), y(0) = 1: after a fast transient y ~ cos t.
struct Stiff : OdeProblem {
  int rhs(double t, const double* y, double* ydot) override {
    ydot[0] = -1e6 * (y[0] - std::cos(t));
    return 0;
  }
  int roots(double, const double*, double*) override { return 0; }
};

// ---- helpers ----

const std::vector<Method> kAll{Method::Dopri45, Method::Rkf45, Method::Adams,
                               Method::Bdf,     Method::Rk4,   Method::Euler};
const std::vector<Method> kAdaptive{Method::Dopri45, Method::Rkf45,
                                    Method::Adams, Method::Bdf};

SolverSettings settings_for(Method m, double tol = 1e-10, double step = 1e-3) {
  SolverSettings s;
  s.method = m;
  s.rtol = s.atol = tol;
  if (is_fixed_step(m)) s.step = step;
  return s;
}

std::string name(Method m) { return std::string(method_name(m)); }

// Integrates to T in output intervals of dt (tstop = T) and returns the
// largest error against `exact`, over all outputs and states.
double max_error(Integrator& in, int n, const std::vector<double>& y0, double T,
                 double dt,
                 const std::function<std::vector<double>(double)>& exact) {
  in.start(0, y0.data());
  std::vector<double> y(n);
  double t = 0, worst = 0;
  int k = 0;
  while (t < T) {
    ++k;
    double tout = k * dt >= T ? T : k * dt;
    StepStatus st = in.advance(tout, T, t, y.data());
    EXPECT_EQ(st, tout == T ? StepStatus::Stopped : StepStatus::Reached)
        << in.failure();
    if (st == StepStatus::Failed) return INFINITY;
    EXPECT_EQ(t, tout);
    std::vector<double> e = exact(t);
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(y[i] - e[i]));
  }
  return worst;
}

double decay_error(const SolverSettings& s, double k) {
  Decay p(k);
  auto in = Integrator::create(s, p, 1, 0);
  return max_error(*in, 1, {1.0}, 10, 0.5,
                   [&](double t) { return std::vector<double>{p.exact(t)}; });
}

double oscillator_error(const SolverSettings& s) {
  Oscillator p;
  auto in = Integrator::create(s, p, 2, 0);
  return max_error(*in, 2, {1.0, 0.0}, 10, 0.5, [](double t) {
    return std::vector<double>{std::cos(t), -std::sin(t)};
  });
}

// ---- names ----

TEST(IntegratorNames, RoundTripCaseInsensitive) {
  EXPECT_EQ(method_names().size(), 6u);
  for (std::string_view n : method_names()) {
    auto m = method_from_name(n);
    ASSERT_TRUE(m.has_value()) << n;
    EXPECT_EQ(method_name(*m), n);
  }
  EXPECT_EQ(method_from_name("DOPRI45"), Method::Dopri45);
  EXPECT_EQ(method_from_name("Rkf45"), Method::Rkf45);
  EXPECT_EQ(method_from_name("BDF"), Method::Bdf);
  EXPECT_EQ(method_from_name("aDaMs"), Method::Adams);
  EXPECT_EQ(method_from_name("RK4"), Method::Rk4);
  EXPECT_EQ(method_from_name("Euler"), Method::Euler);
  EXPECT_FALSE(method_from_name("rk45").has_value());
  EXPECT_FALSE(method_from_name("").has_value());
  EXPECT_FALSE(method_from_name("eulerx").has_value());
  EXPECT_TRUE(is_fixed_step(Method::Rk4));
  EXPECT_TRUE(is_fixed_step(Method::Euler));
  for (Method m : kAdaptive) EXPECT_FALSE(is_fixed_step(m)) << name(m);
}

TEST(IntegratorCreate, RejectsBadSettings) {
  Decay p(1);
  for (Method m : {Method::Rk4, Method::Euler}) {
    SolverSettings s = settings_for(m, 1e-6, 0.0);
    EXPECT_THROW(Integrator::create(s, p, 1, 0), std::invalid_argument) << name(m);
  }
  for (Method m : kAll) {
    SolverSettings s = settings_for(m);
    s.rtol = -1;
    testing::internal::CaptureStderr();
    EXPECT_THROW(Integrator::create(s, p, 1, 0), std::invalid_argument) << name(m);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << name(m);
  }
  EXPECT_THROW(Integrator::create(settings_for(Method::Bdf), p, 0, 0),
               std::invalid_argument);
}

// ---- accuracy ----

TEST(IntegratorAccuracy, AdaptiveMethodsMeetTightTolerances) {
  for (Method m : kAdaptive) {
    SolverSettings s = settings_for(m, 1e-10);
    double e1 = decay_error(s, 1), e3 = decay_error(s, 3), eo = oscillator_error(s);
    std::printf("  %-8s decay k=1 %.2e  k=3 %.2e  oscillator %.2e\n",
                name(m).c_str(), e1, e3, eo);
    EXPECT_LT(e1, 1e-8) << name(m);
    EXPECT_LT(e3, 1e-8) << name(m);
    // The tolerances bound the local error; BDF's global error on the
    // oscillator (1.6 periods) is 2.8e-8 at 1e-10 and needs 1e-11 for 1e-8.
    EXPECT_LT(eo, m == Method::Bdf ? 5e-8 : 1e-8) << name(m);
  }
  double bdf = oscillator_error(settings_for(Method::Bdf, 1e-11));
  std::printf("  bdf      oscillator at tolerance 1e-11: %.2e\n", bdf);
  EXPECT_LT(bdf, 1e-8);
}

TEST(IntegratorAccuracy, Rk4IsAccurateAndFourthOrder) {
  SolverSettings s = settings_for(Method::Rk4, 1e-6, 1e-3);
  double e1 = decay_error(s, 1), e3 = decay_error(s, 3), eo = oscillator_error(s);
  std::printf("  rk4 h=1e-3: decay k=1 %.2e  k=3 %.2e  oscillator %.2e\n", e1, e3, eo);
  EXPECT_LT(e1, 1e-10);
  EXPECT_LT(e3, 1e-10);
  EXPECT_LT(eo, 1e-10);
  // Order: errors well above roundoff, so h = 0.1 -> 0.05.
  double a = oscillator_error(settings_for(Method::Rk4, 1e-6, 0.1));
  double b = oscillator_error(settings_for(Method::Rk4, 1e-6, 0.05));
  double c = decay_error(settings_for(Method::Rk4, 1e-6, 0.1), 3);
  double d = decay_error(settings_for(Method::Rk4, 1e-6, 0.05), 3);
  std::printf("  rk4 error ratio on halving h: oscillator %.2f  decay k=3 %.2f\n",
              a / b, c / d);
  EXPECT_NEAR(a / b, 16, 2.5);
  EXPECT_NEAR(c / d, 16, 2.5);
  // Four evaluations a step (the table is written in FSAL form, see
  // arkode_integrator.cpp), with fixed steps of exactly h.
  Oscillator p;
  auto in = Integrator::create(settings_for(Method::Rk4, 1e-6, 0.01), p, 2, 0);
  double y[2] = {1, 0}, t = 0;
  in->start(0, y);
  ASSERT_EQ(in->advance(1, 1, t, y), StepStatus::Stopped);
  SolverStats st = in->stats();
  EXPECT_NEAR(double(st.steps), 100, 1);
  EXPECT_NEAR(double(st.rhs_evals), 4.0 * st.steps, 2);
  EXPECT_NEAR(st.last_step, 0.01, 1e-12);
}

TEST(IntegratorAccuracy, EulerIsFirstOrder) {
  double a = oscillator_error(settings_for(Method::Euler, 1e-6, 1e-3));
  double b = oscillator_error(settings_for(Method::Euler, 1e-6, 5e-4));
  double c = decay_error(settings_for(Method::Euler, 1e-6, 1e-3), 3);
  double d = decay_error(settings_for(Method::Euler, 1e-6, 5e-4), 3);
  std::printf("  euler h=1e-3: oscillator %.2e decay k=3 %.2e; ratios %.3f %.3f\n",
              a, c, a / b, c / d);
  EXPECT_NEAR(a / b, 2, 0.1);
  EXPECT_NEAR(c / d, 2, 0.1);
  EXPECT_LT(a, 0.1);
}

// Output times between steps come from the interpolant; check fixed-step
// methods there too (h = 0.3 does not divide the output interval 0.25).
TEST(IntegratorAccuracy, FixedStepOutputBetweenSteps) {
  Ramp p;
  for (Method m : {Method::Rk4, Method::Euler}) {
    auto in = Integrator::create(settings_for(m, 1e-6, 0.3), p, 1, 0);
    double y0 = 0, y = 0, t = 0;
    in->start(0, &y0);
    for (int k = 1; k <= 8; ++k) {
      ASSERT_EQ(in->advance(0.25 * k, 100, t, &y), StepStatus::Reached) << name(m);
      EXPECT_EQ(t, 0.25 * k);
      EXPECT_NEAR(y, 0.25 * k, 1e-13) << name(m) << " at t = " << t;
    }
  }
}

// ---- roots ----

TEST(IntegratorRoots, FindsRampCrossingForEveryMethod) {
  for (double sign : {1.0, -1.0}) {
    for (Method m : kAll) {
      // Fixed steps of 0.3 do not land on the root at 1.
      for (double h : {0.3, 1e-3}) {
        if (!is_fixed_step(m) && h != 0.3) continue;
        Ramp p;
        p.sign = sign;
        auto in = Integrator::create(settings_for(m, 1e-10, h), p, 1, 1);
        double y0 = 0, y = 0, t = 0;
        in->start(0, &y0);
        ASSERT_EQ(in->advance(5, 5, t, &y), StepStatus::Root)
            << name(m) << " " << in->failure();
        EXPECT_NEAR(t, 1, 1e-12) << name(m) << " h " << h;
        EXPECT_NEAR(y, 1, 1e-12) << name(m) << " h " << h;
        EXPECT_EQ(in->root_directions(), std::vector<int>{sign > 0 ? 1 : -1})
            << name(m);
        // Continuing without a restart runs on to the stop time.
        EXPECT_EQ(in->advance(5, 5, t, &y), StepStatus::Stopped) << name(m);
        EXPECT_EQ(t, 5);
        EXPECT_NEAR(y, 5, 1e-9) << name(m);
        EXPECT_EQ(in->root_directions(), std::vector<int>{0});
      }
    }
  }
}

TEST(IntegratorRoots, RestartAfterRootContinuesAndStatsAccumulate) {
  for (Method m : kAll) {
    Ramp p;  // y' = 1, root at y = 1: a sawtooth when reset to 0 at each root
    auto in = Integrator::create(settings_for(m, 1e-10, 0.01), p, 1, 1);
    double y = 0, t = 0;
    in->start(0, &y);
    long steps = 0, rhs = 0;
    for (int k = 1; k <= 3; ++k) {
      ASSERT_EQ(in->advance(10, 10, t, &y), StepStatus::Root)
          << name(m) << " root " << k << ": " << in->failure();
      EXPECT_NEAR(t, k, 1e-10) << name(m);
      SolverStats s = in->stats();
      EXPECT_GT(s.steps, steps) << name(m);
      EXPECT_GT(s.rhs_evals, rhs) << name(m);
      EXPECT_EQ(s.restarts, k - 1) << name(m);
      EXPECT_GT(s.last_step, 0) << name(m);
      steps = s.steps;
      rhs = s.rhs_evals;
      y = 0;
      in->start(t, &y);
      // The restart keeps the counts (and reports the last step taken).
      EXPECT_EQ(in->stats().steps, steps) << name(m);
      EXPECT_EQ(in->stats().restarts, k) << name(m);
      EXPECT_GT(in->stats().last_step, 0) << name(m);
    }
    ASSERT_EQ(in->advance(3.5, 3.5, t, &y), StepStatus::Stopped) << name(m);
    EXPECT_NEAR(y, 0.5, 1e-9) << name(m);
  }
}

TEST(IntegratorRoots, SeveralRootFunctionsReportTheirDirections) {
  struct Three : OdeProblem {
    int rhs(double, const double*, double* ydot) override {
      ydot[0] = 1;
      return 0;
    }
    int roots(double, const double* y, double* g) override {
      g[0] = y[0] - 1;    // rises at t = 1
      g[1] = 1.5 - y[0];  // falls at t = 1.5
      g[2] = y[0] - 1;    // rises at t = 1, with g[0]
      return 0;
    }
  };
  for (Method m : kAll) {
    Three p;
    auto in = Integrator::create(settings_for(m, 1e-10, 0.07), p, 1, 3);
    double y = 0, t = 0;
    in->start(0, &y);
    ASSERT_EQ(in->advance(2, 2, t, &y), StepStatus::Root) << name(m);
    EXPECT_NEAR(t, 1, 1e-12);
    EXPECT_EQ(in->root_directions(), (std::vector<int>{1, 0, 1})) << name(m);
    ASSERT_EQ(in->advance(2, 2, t, &y), StepStatus::Root) << name(m);
    EXPECT_NEAR(t, 1.5, 1e-12);
    EXPECT_EQ(in->root_directions(), (std::vector<int>{0, -1, 0})) << name(m);
    ASSERT_EQ(in->advance(2, 2, t, &y), StepStatus::Stopped) << name(m);
  }
}

// A bouncing ball, as a simulator drives it: a root of the height while
// falling, then a restart with the velocity reversed and damped.
TEST(IntegratorRoots, BouncingBallBounceTimes) {
  struct Ball : OdeProblem {
    int rhs(double, const double* y, double* ydot) override {
      ydot[0] = y[1];
      ydot[1] = -9.81;
      return 0;
    }
    int roots(double, const double* y, double* g) override {
      g[0] = y[0];
      return 0;
    }
  };
  for (Method m : kAll) {
    Ball p;
    auto in = Integrator::create(settings_for(m, 1e-10, 1e-3), p, 2, 1);
    double y[2] = {10, 0}, t = 0;
    in->start(0, y);
    double expect = std::sqrt(2 * 10 / 9.81), v = 9.81 * expect;
    for (int bounce = 1; bounce <= 4; ++bounce) {
      ASSERT_EQ(in->advance(100, 100, t, y), StepStatus::Root)
          << name(m) << " bounce " << bounce << ": " << in->failure();
      double tol = m == Method::Euler ? 2e-2 : 1e-9;  // Euler: first order
      EXPECT_NEAR(t, expect, tol) << name(m) << " bounce " << bounce;
      EXPECT_EQ(in->root_directions(), std::vector<int>{-1});
      EXPECT_NEAR(y[1], -v, 10 * tol) << name(m);
      v *= 0.8;
      y[0] = 0;  // exactly on the ground: the root function starts at zero
      y[1] = v;
      in->start(t, y);
      expect += 2 * v / 9.81;
    }
    EXPECT_EQ(in->stats().restarts, 4);
  }
}

// ---- stop times ----

TEST(IntegratorStop, NonRepresentableStopTimeIsHitBitForBit) {
  const double tstop = 0.1 * 3;  // 0.30000000000000004
  for (Method m : kAll) {
    Decay p(1);
    auto in = Integrator::create(settings_for(m, 1e-8, 0.07), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    // tout < tstop: Reached at tout; then tout == tstop: Stopped at tstop.
    ASSERT_EQ(in->advance(0.25, tstop, t, &y), StepStatus::Reached) << name(m);
    EXPECT_EQ(t, 0.25);
    ASSERT_EQ(in->advance(tstop, tstop, t, &y), StepStatus::Stopped) << name(m);
    EXPECT_EQ(t, tstop) << name(m);
    EXPECT_NEAR(y, std::exp(-tstop), m == Method::Euler ? 1e-2 : 1e-6) << name(m);
    // Asking again for the same time returns at once.
    ASSERT_EQ(in->advance(tstop, tstop, t, &y), StepStatus::Stopped) << name(m);
    EXPECT_EQ(t, tstop);
  }
}

TEST(IntegratorStop, SequenceOfStopTimesWithAndWithoutRestarts) {
  for (bool restart : {false, true}) {
    for (Method m : kAll) {
      Oscillator p;
      auto in = Integrator::create(settings_for(m, 1e-10, 1e-3), p, 2, 0);
      double y[2] = {1, 0}, t = 0;
      in->start(0, y);
      for (int k = 1; k <= 20; ++k) {
        double tstop = 0.1 * k;  // mostly not representable
        double tout = k % 3 == 0 ? tstop - 0.05 : tstop;
        StepStatus st = in->advance(tout, tstop, t, y);
        if (tout < tstop) {
          ASSERT_EQ(st, StepStatus::Reached) << name(m) << " k " << k;
          ASSERT_EQ(t, tout);
          st = in->advance(tstop, tstop, t, y);
        }
        ASSERT_EQ(st, StepStatus::Stopped) << name(m) << " k " << k << ": "
                                           << in->failure();
        ASSERT_EQ(t, tstop) << name(m);
        double tol = m == Method::Euler ? 1e-2 : 1e-7;
        EXPECT_NEAR(y[0], std::cos(t), tol) << name(m) << " t " << t;
        EXPECT_NEAR(y[1], -std::sin(t), tol) << name(m) << " t " << t;
        if (restart) in->start(t, y);
      }
      EXPECT_EQ(in->stats().restarts, restart ? 20 : 0);
    }
  }
}

// An earlier call allowed a later stop time, so the solver stepped past the
// stop time asked for now: the result is interpolated and still exact in t.
TEST(IntegratorStop, StopTimeBehindTheSolversInternalTime) {
  const double tstop = 0.1 * 3;
  for (Method m : kAll) {
    Decay p(1);
    auto in = Integrator::create(settings_for(m, 1e-8, 0.07), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    // Fine outputs with a far stop time until the solver has stepped past
    // 0.3 while the outputs are still before it.
    for (int k = 1; k < 300 && in->current_time() <= tstop; ++k)
      ASSERT_EQ(in->advance(0.001 * k, 10, t, &y), StepStatus::Reached) << name(m);
    ASSERT_LT(t, tstop) << name(m);
    ASSERT_GT(in->current_time(), tstop) << name(m);
    ASSERT_EQ(in->advance(tstop, tstop, t, &y), StepStatus::Stopped)
        << name(m) << ": " << in->failure();
    EXPECT_EQ(t, tstop);
    EXPECT_NEAR(y, std::exp(-tstop), m == Method::Euler ? 1e-2 : 1e-7) << name(m);
    // Continuing without and with a restart.
    ASSERT_EQ(in->advance(0.5, 0.5, t, &y), StepStatus::Stopped) << in->failure();
    EXPECT_EQ(t, 0.5);
    in->start(t, &y);
    ASSERT_EQ(in->advance(1, 1, t, &y), StepStatus::Stopped) << in->failure();
    EXPECT_NEAR(y, std::exp(-1.0), m == Method::Euler ? 2e-2 : 1e-7) << name(m);
  }
}

TEST(IntegratorStop, InfiniteStopTimeMeansNone) {
  for (Method m : kAll) {
    Decay p(1);
    auto in = Integrator::create(settings_for(m, 1e-8, 0.01), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    const double inf = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= 4; ++k) {
      ASSERT_EQ(in->advance(0.5 * k, inf, t, &y), StepStatus::Reached)
          << name(m) << ": " << in->failure();
      EXPECT_EQ(t, 0.5 * k);
      EXPECT_NEAR(y, std::exp(-t), m == Method::Euler ? 1e-2 : 1e-6) << name(m);
    }
  }
}

// Fixed steps shortened to land on a stop time return to the set step
// afterwards, with and without a restart.
TEST(IntegratorStop, FixedStepResumesAfterStopTimes) {
  for (bool restart : {false, true}) {
    for (Method m : {Method::Rk4, Method::Euler}) {
      Ramp p;
      auto in = Integrator::create(settings_for(m, 1e-6, 0.1), p, 1, 0);
      double y = 0, t = 0;
      in->start(0, &y);
      for (int k = 1; k <= 4; ++k) {
        ASSERT_EQ(in->advance(0.25 * k, 0.25 * k, t, &y), StepStatus::Stopped);
        if (restart) in->start(t, &y);
      }
      // 0.1 0.2 0.25 | 0.35 0.45 0.5 | 0.6 0.7 0.75 | 0.85 0.95 1.0
      EXPECT_EQ(in->stats().steps, 12) << name(m) << " restart " << restart;
      EXPECT_NEAR(y, 1, 1e-14);
    }
  }
}

// A root right next to an output time: after the restart at the root the
// next tout lies a few ulps ahead, which the solvers refuse to start on.
TEST(IntegratorStop, ToutWithinUlpsOfTheRestartTime) {
  for (Method m : kAll) {
    for (int ulps : {1, 2, 3, 8}) {
      Ramp p;
      auto in = Integrator::create(settings_for(m, 1e-10, 0.01), p, 1, 0);
      double t0 = 0.3, y = 0.3, t = 0;
      in->start(t0, &y);
      double tout = t0;
      for (int i = 0; i < ulps; ++i) tout = std::nextafter(tout, 1.0);
      testing::internal::CaptureStderr();
      StepStatus st = in->advance(tout, 1, t, &y);
      EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
      ASSERT_EQ(st, StepStatus::Reached) << name(m) << " " << ulps << ": "
                                         << in->failure();
      EXPECT_EQ(t, tout);
      EXPECT_NEAR(y, tout, 1e-15);
      ASSERT_EQ(in->advance(1, 1, t, &y), StepStatus::Stopped) << in->failure();
      EXPECT_NEAR(y, 1, 1e-12) << name(m);
    }
  }
}

// ---- failures ----

struct Captured {
  StepStatus status;
  std::string failure;
  double t;
  double current_time;
  std::string stderr_text;
};

Captured run_breaking(Method m, Breaking::Mode mode) {
  Breaking p(mode);
  SolverSettings s = settings_for(m, 1e-6, 0.01);
  s.step = 0.01;  // max step for the adaptive methods: failure near 0.5
  s.max_steps = 20000;
  testing::internal::CaptureStderr();
  auto in = Integrator::create(s, p, 1, 0);
  double y = 1, t = 0;
  in->start(0, &y);
  StepStatus st = in->advance(2, 2, t, &y);
  Captured c{st, in->failure(), t, in->current_time(), ""};
  c.stderr_text = testing::internal::GetCapturedStderr();
  return c;
}

TEST(IntegratorFailure, RightHandSideFailuresAreReportedQuietly) {
  for (auto mode : {Breaking::Recoverable, Breaking::Fatal, Breaking::NotANumber,
                    Breaking::Throws}) {
    for (Method m : kAll) {
      Captured c = run_breaking(m, mode);
      std::printf("  %-8s mode %d: t = %.6f: %s\n", name(m).c_str(), int(mode),
                  c.current_time, c.failure.c_str());
      EXPECT_EQ(c.status, StepStatus::Failed) << name(m) << " mode " << mode;
      EXPECT_EQ(c.stderr_text, "") << name(m) << " mode " << mode;
      EXPECT_NEAR(c.current_time, 0.5, 0.02) << name(m) << " mode " << mode;
      EXPECT_NE(c.failure.find(m == Method::Bdf || m == Method::Adams ? "(CV_"
                                                                        : "(ARK_"),
                std::string::npos)
          << c.failure;
      EXPECT_NE(c.failure.rfind("at t = ", 0), 0u) << c.failure;  // the caller says when
      if (mode == Breaking::Throws) {
        EXPECT_NE(c.failure.find("threw: boom"), std::string::npos) << c.failure;
      }
      if (mode == Breaking::NotANumber) {
        EXPECT_NE(c.failure.find("derivative of state 1 was nan"), std::string::npos)
            << c.failure;
      }
    }
  }
}

// A single recoverable failure: CVODE cuts the step and carries on, and so
// (retried by SundialsIntegrator, since ERKStep in SUNDIALS 6.4 cannot) do
// the adaptive Runge-Kutta methods; the fixed-step ones keep their step and
// stop.
TEST(IntegratorFailure, AdaptiveMethodsRetryRecoverableFailures) {
  struct Once : OdeProblem {
    bool failed = false;
    int rhs(double t, const double* y, double* ydot) override {
      ydot[0] = -y[0];
      if (t > 0.5 && !failed) {
        failed = true;
        return 1;
      }
      return 0;
    }
    int roots(double, const double*, double*) override { return 0; }
  };
  for (Method m : {Method::Bdf, Method::Adams, Method::Dopri45, Method::Rkf45}) {
    Once p;
    auto in = Integrator::create(settings_for(m, 1e-8), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    testing::internal::CaptureStderr();
    ASSERT_EQ(in->advance(1, 1, t, &y), StepStatus::Stopped) << name(m) << ": " << in->failure();
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_TRUE(p.failed);
    EXPECT_NEAR(y, std::exp(-1.0), 1e-6) << name(m);
  }
  for (Method m : {Method::Rk4, Method::Euler}) {
    Once p;
    auto in = Integrator::create(settings_for(m, 1e-8, 0.01), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    testing::internal::CaptureStderr();
    EXPECT_EQ(in->advance(1, 1, t, &y), StepStatus::Failed) << name(m);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_TRUE(p.failed);
    EXPECT_NEAR(in->current_time(), 0.5, 0.01) << name(m);
    // A stage gives ARK_UNREC_RHSFUNC_ERR; Euler's only evaluation is the
    // end-of-step one, which gives ARK_RHSFUNC_FAIL.
    EXPECT_NE(in->failure().find(m == Method::Euler ? "(ARK_RHSFUNC_FAIL)"
                                                    : "(ARK_UNREC_RHSFUNC_ERR)"),
              std::string::npos)
        << in->failure();
    EXPECT_NE(in->failure().find("a fixed-step method keeps its step"), std::string::npos)
        << in->failure();
  }
}

// y' = -y, whose right-hand side is NaN farther than 1e-4 from the solution
// exp(-t): only the stages of a long step reach there, and a shorter step
// gets past. At a loose tolerance the adaptive methods try long steps again
// and again; each time they are retried shorter, and the run completes.
TEST(IntegratorFailure, ARegionOnlyLongStepsReachIsCrossedWithShorterOnes) {
  struct Fenced : OdeProblem {
    long bad = 0;
    int rhs(double t, const double* y, double* ydot) override {
      ydot[0] = std::abs(y[0] - std::exp(-t)) > 1e-4 ? std::nan("") : -y[0];
      bad += std::isnan(ydot[0]);
      return 0;
    }
    int roots(double, const double*, double*) override { return 0; }
  };
  for (Method m : {Method::Dopri45, Method::Rkf45}) {
    Fenced p;
    auto in = Integrator::create(settings_for(m, 1e-3), p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    testing::internal::CaptureStderr();
    ASSERT_EQ(in->advance(5, 5, t, &y), StepStatus::Stopped) << name(m) << ": " << in->failure();
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_GT(p.bad, 0) << name(m);  // the fence was reached, and crossed
    EXPECT_NEAR(y, std::exp(-5.0), 1e-4) << name(m);
    EXPECT_GT(in->stats().steps, 0);
  }
}

TEST(IntegratorFailure, MaxStepsExhaustedIsFailed) {
  for (Method m : kAll) {
    Oscillator p;
    SolverSettings s = settings_for(m, 1e-10, 1e-3);
    s.max_steps = 50;
    testing::internal::CaptureStderr();
    auto in = Integrator::create(s, p, 2, 0);
    double y[2] = {1, 0}, t = 0;
    in->start(0, y);
    StepStatus st = in->advance(10, 10, t, y);
    std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(st, StepStatus::Failed) << name(m);
    EXPECT_EQ(err, "");
    EXPECT_NE(in->failure().find("TOO_MUCH_WORK"), std::string::npos) << in->failure();
    EXPECT_NE(in->failure().find("50 steps"), std::string::npos) << in->failure();
    EXPECT_GT(t, 0) << name(m);
    EXPECT_LT(t, 10) << name(m);
    // max_steps counts per call: the next call gets on further.
    double t1 = t;
    EXPECT_EQ(in->advance(10, 10, t, y), StepStatus::Failed);
    EXPECT_GT(t, t1) << name(m);
  }
}

TEST(IntegratorFailure, ImpossibleTolerancesAreFailed) {
  for (Method m : kAdaptive) {
    Oscillator p;
    SolverSettings s = settings_for(m, 1e-30);
    testing::internal::CaptureStderr();
    auto in = Integrator::create(s, p, 2, 0);
    double y[2] = {1, 0}, t = 0;
    in->start(0, y);
    StepStatus st = in->advance(1, 1, t, y);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    std::printf("  %-8s %s\n", name(m).c_str(), in->failure().c_str());
    EXPECT_EQ(st, StepStatus::Failed) << name(m);
    EXPECT_NE(in->failure().find("TOO_MUCH_ACC"), std::string::npos) << in->failure();
  }
}

TEST(IntegratorFailure, BadCallsAreFailedNotFatal) {
  Decay p(1);
  auto in = Integrator::create(settings_for(Method::Dopri45), p, 1, 0);
  double y = 1, t = 0;
  EXPECT_THROW(in->advance(1, 1, t, &y), std::logic_error);
  in->start(0, &y);
  EXPECT_EQ(in->advance(1, 0.5, t, &y), StepStatus::Failed);
  EXPECT_NE(in->failure().find("tstop"), std::string::npos);
  EXPECT_EQ(in->advance(0, 0, t, &y), StepStatus::Stopped);  // nothing to do
  EXPECT_EQ(t, 0);
  EXPECT_EQ(y, 1);
  EXPECT_EQ(in->advance(0, 1, t, &y), StepStatus::Reached);
  ASSERT_EQ(in->advance(1, 1, t, &y), StepStatus::Stopped);
  EXPECT_EQ(in->advance(0.5, 1, t, &y), StepStatus::Failed);
  EXPECT_EQ(t, 1);
}

// ---- stiffness ----

TEST(IntegratorStiff, BdfNeedsFewStepsWhereDopriNeedsMany) {
  long steps[2];
  int i = 0;
  for (Method m : {Method::Bdf, Method::Dopri45}) {
    Stiff p;
    SolverSettings s = settings_for(m, 1e-6);
    auto in = Integrator::create(s, p, 1, 0);
    double y = 1, t = 0;
    in->start(0, &y);
    ASSERT_EQ(in->advance(1, 1, t, &y), StepStatus::Stopped) << in->failure();
    EXPECT_NEAR(y, std::cos(1.0), 1e-5) << name(m);
    SolverStats st = in->stats();
    std::printf("  stiff: %-8s %ld steps, %ld rhs evals, %ld error-test fails, "
                "%ld nonlinear fails, last step %.3g\n",
                name(m).c_str(), st.steps, st.rhs_evals, st.error_test_failures,
                st.nonlinear_failures, st.last_step);
    steps[i++] = st.steps;
  }
  EXPECT_LT(steps[0], 200);               // bdf
  EXPECT_GT(steps[1], 10 * steps[0]);     // dopri45: stability-limited
}

}  // namespace
}  // namespace clyde::interp
