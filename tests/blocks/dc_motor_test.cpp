// The dcmotor block against hand-computed motions (a2 = 0 unless said):
// spinning up from rest, coasting to a stop at the analytic time and staying
// there with few steps, breaking away under a ramp exactly when the drive
// reaches f1, reversing without sticking, and staying stuck under a sine
// inside the friction band; a step of a sampled drive breaks it away at
// the sample; and the energy balance of the friction over a run with
// reversals and sticking.
#include <algorithm>
#include <cmath>
#include <vector>

#include "blocks/registry.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

// The defaults: the thesis's theta = [0.8 3 0.5 26 10].
constexpr double kA0 = 0.8, kA1 = 3, kF1 = 26, kF2 = 10;

class DcMotor : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
  }
  std::vector<double> event_times(const std::string& what) {
    std::vector<double> out;
    for (const interp::EventRecord& e : results().events)
      if (e.what == what) out.push_back(e.time);
    return out;
  }
  // A drive from a parsed system: r = EXPR of t.
  void drive(const std::string& expr) {
    write("src.t", "CONTINUOUS SYSTEM src\nOUTPUT r\nTIME t\nr = " + expr + "\nEND\n");
    write("wire.t", "CONNECTING SYSTEM wire\nu[m] = r[src]\nEND\n");
  }
};

TEST_F(DcMotor, SpinsUpFromRestUnderAConstantDriveAboveTheBand) {
  ASSERT_TRUE(run("syst m=dcmotor\npar a2: 0\npar u: 40\nstore w y stuck friction\nerror 1e-10\n"
                  "simu 0 2 0.1")) << err();
  // At the start: speed 0, drive 40 > f1, so it turns forwards at once.
  EXPECT_EQ(event_times("mode from 0 to 1"), std::vector<double>{0});
  const double t = 2, w = (40 - kF1) / kA1 * (1 - std::exp(-kA1 * t / kA0));
  EXPECT_NEAR(final_value("w"), w, 1e-8);
  EXPECT_EQ(final_value("stuck"), 0);
  EXPECT_EQ(final_value("friction"), kF1);
}

TEST_F(DcMotor, CoastsToAStopAtTheAnalyticTimeAndStaysThere) {
  const double w0 = 5;
  ASSERT_TRUE(run("syst m=dcmotor\npar a2: 0\ninit w: 5\nstore w y stuck friction\nerror 1e-10\n"
                  "simu 0 10 0.5")) << err();
  const double t_stop = kA0 / kA1 * std::log(1 + kA1 * w0 / kF1);
  const std::vector<double> stops = event_times("sw_speed crossed zero falling");
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_NEAR(stops[0], t_stop, 1e-9 * t_stop);
  EXPECT_EQ(event_times("mode from 1 to 0"), stops);
  // Then it stays at rest: exactly zero speed, friction equal to the drive
  // (0), the angle it stopped at, and no more events.
  // The start (mode and stuck: turning forwards), the crossing, mode, stuck.
  EXPECT_EQ(results().events.size(), 5u);
  EXPECT_EQ(final_value("w"), 0);
  EXPECT_EQ(final_value("stuck"), 1);
  EXPECT_EQ(final_value("friction"), 0);
  // y at the stop: integral of w = (w0 + f1/a1) e^(-a1 t/a0) - f1/a1.
  const double c = w0 + kF1 / kA1;
  const double y_stop = kA0 / kA1 * c * (1 - std::exp(-kA1 * t_stop / kA0)) - kF1 / kA1 * t_stop;
  EXPECT_NEAR(final_value("y"), y_stop, 1e-8);
  // Resting costs the solver little: 34 steps for the whole 10 s when
  // measured (the stop at 0.11 s), one restart.
  EXPECT_LT(results().stats.steps, 60) << results().stats.steps;
  EXPECT_EQ(results().stats.restarts, 1);
}

TEST_F(DcMotor, BreaksAwayWhenARampDriveReachesF1) {
  const double k = 10;
  drive("10*t");
  ASSERT_TRUE(run("syst m=dcmotor src wire\npar a2: 0\nstore w y stuck\nerror 1e-10\nsimu 0 4 0.1"))
      << err();
  const std::vector<double> breaks = event_times("sw_fwd crossed zero rising");
  ASSERT_EQ(breaks.size(), 1u);
  EXPECT_NEAR(breaks[0], kF1 / k, 1e-10);
  // Afterwards a0 w' = k tau - a1 w (tau from the breakaway).
  const double tau = 4 - kF1 / k;
  const double w = k / kA1 * (tau - kA0 / kA1 * (1 - std::exp(-kA1 * tau / kA0)));
  EXPECT_NEAR(final_value("w"), w, 1e-8);
  EXPECT_EQ(final_value("stuck"), 0);
}

TEST_F(DcMotor, ADriveBeyondTheBackwardBandReversesItWithoutSticking) {
  const double w0 = 5, u = -30;
  ASSERT_TRUE(run("syst m=dcmotor\npar a2: 0\npar u: -30\ninit w: 5\nstore w stuck\nerror 1e-10\n"
                  "simu 0 2 0.1")) << err();
  const double t_rev = kA0 / kA1 * std::log(1 + kA1 * w0 / (kF1 - u));
  const std::vector<double> rev = event_times("mode from 1 to -1");
  ASSERT_EQ(rev.size(), 1u);
  EXPECT_NEAR(rev[0], t_rev, 1e-9);
  EXPECT_TRUE(event_times("stuck from 0 to 1").empty());
  const double w = (u + kF2) / kA1 * (1 - std::exp(-kA1 * (2 - t_rev) / kA0));
  EXPECT_NEAR(final_value("w"), w, 1e-8);
}

TEST_F(DcMotor, StaysStuckUnderASineInsideTheBand) {
  drive("8*sin(3*t)");
  ASSERT_TRUE(run("syst m=dcmotor src wire\nstore w y stuck friction r\nsimu 0 10 0.05")) << err();
  const interp::Results& r = results();
  EXPECT_TRUE(r.events.empty()) << r.events.front().what;
  const size_t w = static_cast<size_t>(r.column_of("w")), y = static_cast<size_t>(r.column_of("y")),
               f = static_cast<size_t>(r.column_of("friction")),
               u = static_cast<size_t>(r.column_of("r"));
  for (size_t row = 0; row < r.rows(); ++row) {
    EXPECT_EQ(r.at(row, w), 0);
    EXPECT_EQ(r.at(row, y), 0);
    EXPECT_EQ(r.at(row, f), r.at(row, u));
  }
}

TEST_F(DcMotor, ASampledStepOfTheDriveBreaksItAwayAtTheSample) {
  // A DISCRETE system holds 0 until t = 1, then 40: the motor must leave
  // the band at the sample itself, with no crossing to locate.
  write("step.t", R"(DISCRETE SYSTEM step
OUTPUT r
STATE q
NEW nq
TIME t
TSAMP ts
nq = IF t >= 1 THEN 40 ELSE 0
r = q
ts = t + 0.5
END
)");
  write("wire.t", "CONNECTING SYSTEM wire\nu[m] = r[step]\nEND\n");
  ASSERT_TRUE(run("syst m=dcmotor step wire\npar a2: 0\nstore w stuck\nerror 1e-10\nsimu 0 3 0.1"))
      << err();
  const std::vector<double> breaks = event_times("mode from 0 to 1");
  ASSERT_EQ(breaks.size(), 1u);
  EXPECT_EQ(breaks[0], 1.5);  // the sample after t = 1 makes q = 40
  const double w = (40 - kF1) / kA1 * (1 - std::exp(-kA1 * 1.5 / kA0));
  EXPECT_NEAR(final_value("w"), w, 1e-8);
}

TEST_F(DcMotor, TheDrivesWorkIsTheEnergyStoredPlusWhatTheFrictionDissipated) {
  // int u w dt = [a0 w^2/2 + a2 y^2/2] + int a1 w^2 dt + int F w dt, with
  // F w = f1 w forwards, f2 |w| backwards and 0 while stuck (w = 0): the
  // meter integrates the three powers beside the motor (a2 = 0.5, the
  // default), under a drive that reverses the motor and, near its own
  // zeros, leaves it stuck for a while.
  drive("35*sin(2*t) + 8*sin(5.3*t)");
  write("meter.t", R"(CONTINUOUS SYSTEM meter
INPUT drive speed torque
STATE work viscous coulomb
DER dwork dviscous dcoulomb
dwork = drive*speed
dviscous = a1*speed*speed
dcoulomb = torque*speed
a1: 3
END
)");
  write("wire.t", "CONNECTING SYSTEM wire\nu[m] = r[src]\ndrive[meter] = r[src]\nspeed[meter] = w[m]\n"
                  "torque[meter] = friction[m]\nEND\n");
  ASSERT_TRUE(run("syst m=dcmotor src meter wire\nstore y w work viscous coulomb stuck\nerror 1e-11\n"
                  "simu 0 10 0.01")) << err();
  // Turning both ways (through a stop or straight across zero speed) and
  // stuck in between.
  int forwards = 0, backwards = 0, stops = 0;
  for (const interp::EventRecord& e : results().events) {
    forwards += e.what == "mode from 0 to 1" || e.what == "mode from -1 to 1";
    backwards += e.what == "mode from 0 to -1" || e.what == "mode from 1 to -1";
    stops += e.what == "stuck from 0 to 1";
  }
  EXPECT_GE(forwards, 3);
  EXPECT_GE(backwards, 3);
  EXPECT_GE(stops, 3);
  const double y = final_value("y"), w = final_value("w");
  const double stored = kA0 * w * w / 2 + 0.5 * y * y / 2;
  const double work = final_value("work"), viscous = final_value("viscous"), coulomb = final_value("coulomb");
  EXPECT_GT(coulomb, 0);
  EXPECT_GT(viscous, 0);
  // Measured: 651.07 = 32.21 + 307.60 + 311.26 (stored, viscous, Coulomb)
  // to 2.5e-14 relative.
  EXPECT_NEAR(work, stored + viscous + coulomb, 1e-10 * work) << work << " " << stored << " " << viscous << " "
                                                                << coulomb;
  // At every stored point, not only the end.
  const interp::Results& r = results();
  const size_t cy = static_cast<size_t>(r.column_of("y")), cw = static_cast<size_t>(r.column_of("w")),
               cwork = static_cast<size_t>(r.column_of("work")), cv = static_cast<size_t>(r.column_of("viscous")),
               cc = static_cast<size_t>(r.column_of("coulomb"));
  double worst = 0;
  for (size_t k = 0; k < r.rows(); ++k) {
    const double e = kA0 * r.at(k, cw) * r.at(k, cw) / 2 + 0.5 * r.at(k, cy) * r.at(k, cy) / 2 + r.at(k, cv) +
                     r.at(k, cc) - r.at(k, cwork);
    worst = std::max(worst, std::fabs(e));
  }
  EXPECT_LT(worst, 1e-10 * work) << worst;
}

}  // namespace
}  // namespace clyde::test
