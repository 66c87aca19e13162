// The open-loop DC motor of interpreter/ident (thesis eq. 6-1 integrated
// exactly between samples) against hand-computed motions (spinning up, a
// coast to a stop inside an interval, breakaway under a ramp, a
// spring-mass with Coulomb friction whose swings lose 2F/k each half
// period until it sticks) and against the dcmotor block simulated by the
// engine with the same drive through a `table` source, held and
// interpolated, over runs with reversals and sticking.
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/ident/dcmotor_simulation.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::Hold;
using interp::MotorParameters;
using interp::simulate_dcmotor;

constexpr MotorParameters kThesis{0.8, 3, 0.5, 26, 10};

std::vector<double> grid(double h, int n) {
  std::vector<double> t(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) t[static_cast<size_t>(k)] = k * h;
  return t;
}

TEST(DcMotorSimulation, SpinsUpUnderAConstantDriveAboveTheBand) {
  MotorParameters p = kThesis;
  p.a2 = 0;
  const std::vector<double> t = grid(0.1, 21), u(t.size(), 40);
  const interp::MotorTrajectory m = simulate_dcmotor(p, t, u, Hold::Zero, 0, 0);
  const double c = (40 - p.f1) / p.a1, tc = p.a0 / p.a1;
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(m.w[k], c * (1 - std::exp(-t[k] / tc)), 1e-13) << t[k];
    EXPECT_NEAR(m.y[k], c * (t[k] - tc * (1 - std::exp(-t[k] / tc))), 1e-13) << t[k];
    EXPECT_EQ(m.mode[k], 1);
  }
  EXPECT_TRUE(m.switch_times.empty());
}

TEST(DcMotorSimulation, StaysStuckUnderADriveInsideTheBand) {
  const std::vector<double> t = grid(0.05, 41);
  std::vector<double> u;
  for (double tk : t) u.push_back(8 + 15 * std::sin(3 * tk));  // -f2 < u - a2 y0 < f1
  const interp::MotorTrajectory m = simulate_dcmotor(kThesis, t, u, Hold::Linear, 0.5, 0);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(m.y[k], 0.5);
    EXPECT_EQ(m.w[k], 0);
    EXPECT_EQ(m.mode[k], 0);
  }
  EXPECT_TRUE(m.switch_times.empty());
}

TEST(DcMotorSimulation, CoastsToAStopInsideAnIntervalAtTheAnalyticTime) {
  MotorParameters p = kThesis;
  p.a2 = 0;
  const double w0 = 5;
  const std::vector<double> t = grid(0.05, 21), u(t.size(), 0);
  const interp::MotorTrajectory m = simulate_dcmotor(p, t, u, Hold::Zero, 0, w0);
  const double t_stop = p.a0 / p.a1 * std::log(1 + p.a1 * w0 / p.f1);  // 0.1214601349662
  ASSERT_EQ(m.switch_times.size(), 1u);
  EXPECT_NEAR(m.switch_times[0], t_stop, 4e-16);
  const double c = w0 + p.f1 / p.a1;
  const double y_stop = p.a0 / p.a1 * c * (1 - std::exp(-p.a1 * t_stop / p.a0)) - p.f1 / p.a1 * t_stop;
  EXPECT_NEAR(m.y.back(), y_stop, 1e-14);
  EXPECT_EQ(m.w.back(), 0);
  EXPECT_EQ(m.mode[3], 0);
  EXPECT_EQ(m.mode[2], 1);
}

TEST(DcMotorSimulation, BreaksAwayWhenALinearlyHeldRampReachesF1) {
  MotorParameters p = kThesis;
  p.a2 = 0;
  const std::vector<double> t = grid(0.3, 14);  // the breakaway at 2.6 lies inside (2.4, 2.7)
  std::vector<double> u;
  for (double tk : t) u.push_back(10 * tk);
  const interp::MotorTrajectory m = simulate_dcmotor(p, t, u, Hold::Linear, 0, 0);
  ASSERT_EQ(m.switch_times.size(), 1u);
  EXPECT_NEAR(m.switch_times[0], 2.6, 1e-15);
  // a0 w' = 10 tau - a1 w after it.
  const double tau = t.back() - 2.6, tc = p.a0 / p.a1;
  EXPECT_NEAR(m.w.back(), 10 / p.a1 * (tau - tc * (1 - std::exp(-tau / tc))), 1e-13);
}

TEST(DcMotorSimulation, ASpringMassWithCoulombFrictionLoses2FOverKEachSwingThenSticks) {
  // a0 = k = 1, no viscous friction, F = 0.1 both ways, released at y = 1:
  // each half period pi it stops and reverses 0.2 nearer the centre (-0.8,
  // 0.6, -0.4, 0.2), and at 0 the spring's drive is inside the band.
  const MotorParameters p{1, 0, 1, 0.1, 0.1};
  const std::vector<double> t = grid(0.7, 30), u(t.size(), 0);
  const interp::MotorTrajectory m = simulate_dcmotor(p, t, u, Hold::Zero, 1, 0);
  ASSERT_EQ(m.switch_times.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(m.switch_times[static_cast<size_t>(i)], (i + 1) * std::numbers::pi, 1e-13) << i;
  EXPECT_NEAR(m.y.back(), 0, 1e-14);
  EXPECT_EQ(m.w.back(), 0);
  EXPECT_EQ(m.mode.back(), 0);
  // Between the stops: y = -0.1 + 0.9 cos t backwards first.
  EXPECT_NEAR(m.y[2], 0.1 + 0.9 * std::cos(1.4), 1e-14);
}

TEST(DcMotorSimulation, RefusesParametersThatAreNoMotor) {
  EXPECT_EQ(interp::motor_parameters_problem(kThesis), "");
  EXPECT_NE(interp::motor_parameters_problem({0, 3, 0.5, 26, 10}), "");
  EXPECT_NE(interp::motor_parameters_problem({0.8, 3, 0.5, -11, 10}), "");
  EXPECT_EQ(interp::motor_parameters_problem({0.8, -3, -0.5, 26, 10}), "");
  EXPECT_THROW(simulate_dcmotor({0, 1, 1, 1, 1}, {0, 1}, {0, 0}, Hold::Zero, 0, 0), std::invalid_argument);
}

// The same drive through a table source into the dcmotor block, simulated
// by the engine at tight tolerances.
class DcMotorAgainstTheBlock : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
  }
  // A drive of two tones and a square, held or interpolated at 1/256 s
  // over 4 s: it reverses the motor, and it sticks where the drive stays
  // inside the band for a while.
  void compare(Hold hold, double tolerance) {
    const double h = 1.0 / 256;
    const std::vector<double> t = grid(h, 1025);
    std::vector<double> u;
    for (double tk : t)
      u.push_back(30 * std::sin(2 * std::numbers::pi * 0.5 * tk) + 12 * std::sin(2 * std::numbers::pi * 1.7 * tk) +
                  (std::fmod(tk, 1.0) < 0.5 ? 6 : -6));
    std::ostringstream csv;
    csv.precision(17);
    csv << "t,u\n";
    for (size_t k = 0; k < t.size(); ++k) csv << t[k] << ',' << u[k] << '\n';
    write("drive.csv", csv.str());
    write("wire.t", "CONNECTING SYSTEM wire\nu[m] = y[d]\nEND\n");
    const std::string how = hold == Hold::Zero ? "zoh" : "linear";
    ASSERT_TRUE(run("syst m=dcmotor d=table(drive.csv,u," + how + ") wire\nstore y[m] w\nerror 1e-12\nsimu 0 4 " +
                    interp::format_number(h)))
        << err();
    const interp::Results& r = results();
    ASSERT_EQ(r.rows(), t.size());
    const interp::MotorTrajectory m = simulate_dcmotor(kThesis, t, u, hold, 0, 0);
    const size_t y = static_cast<size_t>(r.column_of("y[m]")), w = static_cast<size_t>(r.column_of("w"));
    double worst_y = 0, worst_w = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      ASSERT_EQ(r.time[k], t[k]);
      worst_y = std::max(worst_y, std::fabs(r.at(k, y) - m.y[k]));
      worst_w = std::max(worst_w, std::fabs(r.at(k, w) - m.w[k]));
    }
    EXPECT_LT(worst_y, tolerance);
    EXPECT_LT(worst_w, tolerance);
    // The run stopped, reversed and stuck as often as the engine's did.
    int engine_switches = 0;
    for (const interp::EventRecord& e : r.events)
      if (e.what.rfind("mode from", 0) == 0 && e.time > 0) ++engine_switches;
    EXPECT_EQ(static_cast<int>(m.switch_times.size()), engine_switches);
    EXPECT_GE(m.switch_times.size(), 4u);
    int stuck_samples = 0;
    for (int mode : m.mode) stuck_samples += mode == 0;
    EXPECT_GT(stuck_samples, 10);
    std::cout << how << ": worst |y - y_block| " << worst_y << ", |w - w_block| " << worst_w << ", "
              << m.switch_times.size() << " switches, " << stuck_samples << " samples stuck\n";
  }
};

TEST_F(DcMotorAgainstTheBlock, AgreesWithAHeldDrive) { compare(Hold::Zero, 1e-10); }  // measured 1.1e-13
TEST_F(DcMotorAgainstTheBlock, AgreesWithAnInterpolatedDrive) { compare(Hold::Linear, 1e-10); }  // measured 8.6e-14

}  // namespace
}  // namespace clyde::test
