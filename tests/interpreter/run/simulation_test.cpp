// Simulations of parsed systems against analytic solutions: every method,
// discrete sampling, zero-crossing location, failures that keep their data.
#include <cmath>
#include <numbers>

#include "interpreter/run/simulator.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kDecay = R"(CONTINUOUS SYSTEM decay
STATE x
DER dx
dx = -k*x
k: 2
x: 1
END
)";

constexpr const char* kOscillator = R"(CONTINUOUS SYSTEM osc
" x'' = -w^2 x
STATE x v
DER dx dv
dx = v
dv = -w^2*x
w: 1.5
x: 1
END
)";

class Simulation : public SessionTest {};

double max_error(const interp::Results& r, const std::string& name,
                 const std::function<double(double)>& exact) {
  const int c = r.column_of(name);
  EXPECT_GE(c, 0);
  double e = 0;
  for (size_t i = 0; i < r.rows(); ++i)
    e = std::max(e, std::fabs(r.at(i, static_cast<size_t>(c)) - exact(r.time[i])));
  return e;
}

TEST_F(Simulation, DecayMatchesTheExponentialWithEveryVariableStepMethod) {
  write("decay.t", kDecay);
  for (const char* method : {"dopri45", "rkf45", "adams", "bdf"}) {
    ASSERT_TRUE(run(std::string("syst decay\nalgor ") + method + "\nerror 1e-11\nsimu 0 10 0.1"))
        << err();
    EXPECT_LT(max_error(results(), "x", [](double t) { return std::exp(-2 * t); }), 1e-8) << method;
    EXPECT_EQ(results().rows(), 101u);
    EXPECT_EQ(results().time.back(), 10.0);
  }
}

TEST_F(Simulation, OscillatorMatchesTheCosineWithEveryVariableStepMethod) {
  write("osc.t", kOscillator);
  for (const char* method : {"dopri45", "rkf45", "adams", "bdf"}) {
    ASSERT_TRUE(run(std::string("syst osc\nalgor ") + method + "\nerror 1e-11\nsimu 0 10 0.05"))
        << err();
    EXPECT_LT(max_error(results(), "x", [](double t) { return std::cos(1.5 * t); }), 1e-8) << method;
    EXPECT_LT(max_error(results(), "v", [](double t) { return -1.5 * std::sin(1.5 * t); }), 1e-8)
        << method;
  }
}

TEST_F(Simulation, FixedStepMethodsHaveTheirOrder) {
  write("osc.t", kOscillator);
  auto error_with = [&](const std::string& method, double h) {
    EXPECT_TRUE(run("syst osc\nalgor " + method + " " + std::to_string(h) + "\nsimu 0 2 0.1")) << err();
    return max_error(results(), "x", [](double t) { return std::cos(1.5 * t); });
  };
  const double rk4 = error_with("rk4", 0.01), rk4_half = error_with("rk4", 0.005);
  EXPECT_LT(rk4, 1e-8);
  EXPECT_NEAR(rk4 / rk4_half, 16, 2);
  const double euler = error_with("euler", 0.001), euler_half = error_with("euler", 0.0005);
  EXPECT_NEAR(euler / euler_half, 2, 0.1);
}

TEST_F(Simulation, ASwitchIsLocatedNotSteppedOver) {
  // x runs at slope 1 until it reaches 1, then at 0.25: x(2) = 1.25 exactly
  // when the switch is found at t = 1.
  write("sw.t", R"(CONTINUOUS SYSTEM sw
STATE x
DER dx
dx = IF x < 1 THEN 1 ELSE 0.25
END
)");
  for (const char* method : {"dopri45 0.3", "rkf45", "adams", "bdf", "rk4 0.3", "euler 0.3"}) {
    ASSERT_TRUE(run(std::string("syst sw\nalgor ") + method + "\nerror 1e-10\nsimu 0 2 0.5")) << err();
    EXPECT_NEAR(final_value("x"), 1.25, 1e-9) << method;
    ASSERT_EQ(results().events.size(), 1u) << method;
    EXPECT_NEAR(results().events[0].time, 1.0, 1e-9) << method;
  }
  ASSERT_TRUE(run("disp events"));
  EXPECT_NE(out().find("t = 1  x < 1 in dx[sw] (sw.t:4) became false"), std::string::npos) << out();
}

TEST_F(Simulation, AbsSignMinMaxSwitchAtTheirKinks) {
  // Each derivative switches at t = 1; integrals from 0 to 3 in closed form.
  write("kinks.t", R"(CONTINUOUS SYSTEM kinks
STATE a s lo hi
DER da ds dlo dhi
TIME t
da = abs(t - 1)
ds = sign(t - 1)
dlo = min(1, 2 - t)
dhi = max(t, 1)
END
)");
  ASSERT_TRUE(run("syst kinks\nalgor dopri45\nerror 1e-12\nsimu 0 3 1")) << err();
  EXPECT_NEAR(final_value("a"), 0.5 + 2.0, 1e-10);   // 1/2 + 2^2/2
  EXPECT_NEAR(final_value("s"), -1 + 2.0, 1e-10);
  // min(1, 2-t): 1 on [0,1], 2-t on [1,3]: 1 + [2t - t^2/2]_1^3 = 1 + 1.5 - 1.5 = 1.
  EXPECT_NEAR(final_value("lo"), 1.0, 1e-10);
  // max(t, 1): 1 on [0,1], t on [1,3]: 1 + 4 = 5.
  EXPECT_NEAR(final_value("hi"), 5.0, 1e-10);
  EXPECT_EQ(results().events.size(), 4u);
}

TEST_F(Simulation, FloorJumpsAreLocated) {
  write("steps.t", R"(CONTINUOUS SYSTEM steps
STATE x
DER dx
TIME t
dx = floor(t) + mod(t, 0.5)
END
)");
  ASSERT_TRUE(run("syst steps\nerror 1e-12\nsimu 0 2.2 1.1")) << err();
  // integral of floor(t) over [0, 2.2] = 0 + 1 + 0.4; of mod(t, 0.5): 4 full
  // teeth of 0.125 plus 0.2^2/2.
  EXPECT_NEAR(final_value("x"), 1.4 + 0.5 + 0.02, 1e-10);
}

TEST_F(Simulation, SampledIntegratorFollowsTheExactDifferenceEquation) {
  // A P controller sampling an integrator x' = u with a held u: at the
  // sampling instants x_{k+1} = x_k + h K (r - x_k), exactly.
  write("loop.t", R"(CONTINUOUS SYSTEM plant
INPUT u
OUTPUT x
STATE x
DER dx
dx = u
END
DISCRETE SYSTEM ctrl
INPUT y
OUTPUT u
STATE n
NEW nn
TIME t
TSAMP ts
u = gain*(r - y)
nn = n + 1
ts = t + h
gain: 2
r: 1
h: 0.1
END
CONNECTING SYSTEM wires
u[plant] = u[ctrl]
y[ctrl] = x[plant]
END
)");
  ASSERT_TRUE(run("syst loop\nerror 1e-12\nstore x u n\nsimu 0 2 0.1")) << err();
  const interp::Results& r = results();
  const int x = r.column_of("x"), n = r.column_of("n");
  for (size_t i = 0; i < r.rows(); ++i) {
    const double expected = 1 - std::pow(1 - 0.1 * 2, static_cast<double>(i));
    EXPECT_NEAR(r.at(i, x), expected, 1e-12) << "t = " << r.time[i];
  }
  // The state counts the samples; the one at t = 2 is due exactly at the end.
  EXPECT_GE(r.at(r.rows() - 1, n), 20);
}

TEST_F(Simulation, DiscreteOutputsAreHeldBetweenSamples) {
  write("count.t", R"(DISCRETE SYSTEM count
OUTPUT y
STATE n
NEW nn
TIME t
TSAMP ts
y = n
nn = n + 1
ts = t + 0.25
END
)");
  ASSERT_TRUE(run("syst count\nsimu 0 1 0.125")) << err();
  const interp::Results& r = results();
  const int y = r.column_of("y");
  ASSERT_EQ(r.rows(), 9u);
  // Samples at 0, 0.25, 0.5, 0.75, 1: y holds the count of samples before.
  const double expected[] = {0, 0, 1, 1, 2, 2, 3, 3, 4};
  for (size_t i = 0; i < r.rows(); ++i) EXPECT_EQ(r.at(i, y), expected[i]) << r.time[i];
}

TEST_F(Simulation, TwoDiscreteSystemsWithDifferentPeriods) {
  write("two.t", R"(DISCRETE SYSTEM fast
STATE n
NEW nn
TIME t
TSAMP ts
nn = n + 1
ts = t + 0.1
END
DISCRETE SYSTEM slow
STATE n
NEW nn
TIME t
TSAMP ts
nn = n + 1
ts = t + 0.3
END
)");
  ASSERT_TRUE(run("syst two\nstore n[fast] n[slow]\nsimu 0 0.95 0.95")) << err();
  EXPECT_EQ(final_value("n[fast]"), 10);  // samples at 0, 0.1, ..., 0.9
  EXPECT_EQ(final_value("n[slow]"), 4);   // at 0, 0.3, 0.6, 0.9
}

TEST_F(Simulation, ContinuingGoesOnFromTheLastState) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nerror 1e-11\nsimu 0 1 0.5\nsimu cont 2")) << err();
  EXPECT_EQ(results().time.front(), 1.0);
  EXPECT_NEAR(final_value("x"), std::exp(-4.0), 1e-9);
}

TEST_F(Simulation, ParametersChangeBetweenRunsWithoutReloading) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nerror 1e-11\nsimu 0 1\npar k: 3\nsimu")) << err();
  EXPECT_NEAR(final_value("x"), std::exp(-3.0), 1e-9);
  ASSERT_TRUE(run("init x: 2\nsimu")) << err();
  EXPECT_NEAR(final_value("x"), 2 * std::exp(-3.0), 1e-9);
}

TEST_F(Simulation, ABlowUpStopsTheRunAndKeepsTheDataUpToIt) {
  write("blow.t", R"(CONTINUOUS SYSTEM blow
" x' = x^2 from x = 1: x = 1/(1 - t) blows up at t = 1
STATE x
DER dx
dx = x^2
x: 1
END
)");
  EXPECT_FALSE(run("syst blow\nalgor bdf\nsimu 0 2 0.01"));
  EXPECT_NE(err().find("simulation failed"), std::string::npos) << err();
  EXPECT_NE(err().find("kept"), std::string::npos) << err();
  const interp::Results& r = results();
  ASSERT_GT(r.rows(), 90u);
  EXPECT_LT(r.time.back(), 1.0);
  EXPECT_GT(r.time.back(), 0.9);
  ASSERT_TRUE(run("export blow.csv"));
  EXPECT_NE(read("blow.csv").find("0.5,2"), std::string::npos);
}

TEST_F(Simulation, NonFiniteDerivativesAtTheStartNameTheirCause) {
  write("bad.t", R"(CONTINUOUS SYSTEM bad
STATE x
DER dx
q = 1/d
dx = q*x
d: 0
x: 1
END
)");
  EXPECT_FALSE(run("syst bad\nsimu 0 1"));
  EXPECT_EQ(err(),
            "cmd:2:1: error: simulation failed: at t = 0 (the start) the derivatives are not "
            "finite: d/dt x (no step was made; the last run stays the latest)\n"
            "  simu 0 1\n"
            "  ^~~~\n"
            "bad.t:4:1: note: q[bad] = inf: 1/d = inf for d = 0 (with d = 0)\n"
            "  q = 1/d\n"
            "  ^\n"
            "bad.t:5:1: note: dx[bad] = inf (with q = inf, x = 1)\n"
            "  dx = q*x\n"
            "  ^~\n");
  EXPECT_EQ(session().results(), nullptr);  // a run refused at the start is not kept
}

// x' = 1/(t - 0.5): the derivative is infinite at t = 0.5, and no step gets
// past. The failure says what happened and where first, the statement next,
// the solver's own words and code last, for every kind of solver: CVODE cuts
// its step to nothing and ends with CV_TOO_MUCH_WORK, ERKStep with
// ARK_UNREC_RHSFUNC_ERR, and both times the infinite value leads.
constexpr const char* kPole = R"(CONTINUOUS SYSTEM pole
STATE x
DER dx
TIME t
dx = 1/(t - 0.5)
END
)";

TEST_F(Simulation, ASolverFailureLeadsWithWhatHappenedAndEndsWithTheSolversCode) {
  write("pole.t", kPole);
  for (const char* method : {"bdf", "adams", "dopri45", "rkf45", "rk4"}) {
    EXPECT_FALSE(run(std::string("syst pole\nalgor ") + method + "\nsimu 0 1 0.1")) << method;
    const std::string e = err();
    EXPECT_EQ(e.rfind("cmd:3:1: error: simulation failed: values stopped being finite at t = 0.5 "
                      "(dx became inf); the results up to there are kept\n"
                      "  simu 0 1 0.1\n"
                      "  ^~~~\n"
                      "pole.t:5:1: note: dx[pole] = inf: 1/(t - 0.5) = inf for t - 0.5 = 0 (with t = 0.5)\n"
                      "  dx = 1/(t - 0.5)\n"
                      "  ^~\n"
                      "note: " + std::string(method) + " stopped at t = 0.5",
                      0),
              0u)
        << e;
    const std::string code = std::string(method)[0] == 'b' || std::string(method)[0] == 'a'
                                 ? "(CV_TOO_MUCH_WORK)\n"
                                 : "(ARK_UNREC_RHSFUNC_ERR)\n";
    ASSERT_GE(e.size(), code.size());
    EXPECT_EQ(e.substr(e.size() - code.size()), code) << e;
    EXPECT_EQ(e.find("the simulation stopped"), std::string::npos) << e;
  }
}

// A failure with nothing non-finite in the failing stretch names the time
// the solver could not get past, and does not blame values.
TEST_F(Simulation, AFailureWithoutNonFiniteValuesSaysWhereTheSolverStopped) {
  write("stiff.t", R"(CONTINUOUS SYSTEM stiff
STATE x
DER dx
TIME t
dx = -1e7*(x - cos(t))
x: 0
END
)");
  EXPECT_FALSE(run("syst stiff\nalgor dopri45\nsimu 0 1 0.5"));
  const std::string e = err();
  EXPECT_EQ(e.rfind("cmd:3:1: error: simulation failed: the solver could not continue past t = ", 0),
            0u)
      << e;
  EXPECT_EQ(e.find("finite"), std::string::npos) << e;
  EXPECT_NE(e.find("note: dopri45 stopped at t = "), std::string::npos) << e;
  EXPECT_NE(e.find("steps without reaching t = 0.5 (ARK_TOO_MUCH_WORK)\n"), std::string::npos) << e;
}

// Ends whose difference overflows (found while fuzzing sessions: the store-point
// count was NaN cast to an integer) are refused before any step.
TEST_F(Simulation, AnIntervalWhoseLengthOverflowsIsRefused) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay")) << err();
  interp::RunRequest req;
  req.t0 = -1e308;
  req.t1 = 1e308;
  const auto r = session().simulate(req, {});
  ASSERT_TRUE(r->failure);
  EXPECT_EQ(r->failure->message,
            "the interval from -1e+308 to 1e+308 is too long: its length is beyond the largest number");
  EXPECT_EQ(session().results(), nullptr);  // refused before its first step: not kept
}

// An interrupt already set when a run starts refuses the first evaluation
// of the derivatives; the run stops as interrupted (found by session_fuzz:
// the start check took the refusal for non-finite values and read the
// values of an evaluation never made).
TEST_F(Simulation, AnInterruptAtTheStartStopsTheRunAsInterrupted) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay")) << err();
  interp::Simulator sim(*session().model(), session().settings());
  interp::RunState state;
  const std::atomic<bool> interrupt{true};
  const interp::Results r = sim.run(state, {}, {}, interp::RunRequest{}, {}, &interrupt);
  EXPECT_TRUE(r.interrupted);
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->message, "interrupted at t = 0");
}

}  // namespace
}  // namespace clyde::test
