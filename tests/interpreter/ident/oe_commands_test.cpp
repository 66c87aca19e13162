// IDENT OE in a session: the chapter 6 motor's five parameters recovered
// from its closed loop's record by the open-loop motor replaying the drive,
// a seeded Monte Carlo of noisy data sets against the reported intervals,
// parameters held at their settings, and failures that change nothing.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "blocks/registry.hpp"
#include "interpreter/ident/identification.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

// Whether this is the sanitised build (scripts/test's second run), where
// the motor's Monte Carlo fits a few sets, for memory and undefined
// behaviour, instead of the 50 its statistics need (which take two minutes
// there, and run in the Release build).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// dsc1 holding dcmotor at a square demand of +-2 rad, period 4 s (thesis
// section 6.2.3's test at Kp = 100), and the motor alone replaying the
// recorded control signal.
constexpr const char* kServo =
    "CONNECTING SYSTEM servo\nw[c] = y[sq]\ny[c] = y[m]\nu[m] = u[c]\nEND\n";
constexpr const char* kReplay = "CONNECTING SYSTEM replay\nu[m] = y[d]\nEND\n";
constexpr const char* kLag =
    "CONTINUOUS SYSTEM lag\nINPUT u\nSTATE x\nDER dx\ndx = (K*u - x)/tau\nK: 2\ntau: 0.3\nc: 1\nEND\n";
constexpr const char* kDrive = "CONNECTING SYSTEM drive\nu[lag] = y[src]\nEND\n";

class IdentOe : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    write("servo.t", kServo);
    write("replay.t", kReplay);
    write("lag.t", kLag);
    write("drive.t", kDrive);
  }
  const interp::LeastSquaresFit& fit() { return session().identification()->fit; }
  double setting(const std::string& name) {
    std::optional<double> v;
    for (size_t i = 0; i < session().model()->variables().size(); ++i)
      if (session().model()->display_name(static_cast<int>(i)) == name) v = session().setting(static_cast<int>(i));
    EXPECT_TRUE(v) << name;
    return v.value_or(NAN);
  }
  // The lag's data (run 1) and a noisy copy kept as run 2.
  void lag_data(double sigma, std::mt19937& rng) {
    ASSERT_TRUE(run("syst lag src=square drive\npar period: 1\nstore x\nsimu 0 4 0.02\n")) << err();
    interp::Results noisy = results();
    std::normal_distribution<double> noise(0, sigma);
    for (double& v : noisy.data) v += noise(rng);
    session().keep(std::move(noisy));
  }
};

TEST_F(IdentOe, TheMotorFromItsClosedLoopRecord) {
  ASSERT_TRUE(run("syst m=dcmotor c=dsc1 sq=square servo\npar amplitude[sq]: 2\npar period[sq]: 4\n"
                  "store u[c] y[m]\nsimu 0 8 0.00390625\nexport out/drive.csv u[c]\n"
                  "ident ls dcmotor u[c] -> y[m]\n"
                  "syst m=dcmotor d=table(out/drive.csv) replay\n"
                  "ident oe a0 a1 a2 f1 f2 -> y[m] from 1 start ls")) << err();
  const double truth[] = {0.8, 3, 0.5, 26, 10};
  // Least squares through the filters is biased by sticking and the
  // saturated drive (a2 by 65 %); the output-error fit is exact to the
  // solver's accuracy: the replay runs the same steps as the record.
  const interp::Identification& id = *session().identification();
  EXPECT_EQ(id.method, "output error");
  EXPECT_EQ(id.data_run, 1);
  EXPECT_GT(std::abs(id.start(2) - 0.5), 0.1);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(fit().theta(j), truth[j], 1e-8 * truth[j]) << j;
  EXPECT_LT(fit().rms_residual, 1e-9);
  EXPECT_NEAR(setting("a2"), 0.5, 1e-8);
  EXPECT_NE(out().find("par set to the estimates: a0 = 0.8"), std::string::npos) << out();
  EXPECT_NE(out().find("central differences"), std::string::npos) << out();
  // The kept run: measured, simulated and their difference.
  const interp::Results& r = results();
  EXPECT_EQ(id.fit_run, r.number);
  ASSERT_EQ(r.names, (std::vector<std::string>{"y_m_measured", "y_m_simulated", "y_m_error"}));
  EXPECT_EQ(r.rows(), 2049u);
  for (size_t k = 0; k < r.rows(); k += 97) EXPECT_DOUBLE_EQ(r.at(k, 2), r.at(k, 1) - r.at(k, 0));
  ASSERT_TRUE(run("export out/oe.csv y_m_measured y_m_simulated\nident")) << err();
  EXPECT_NE(out().find("ident output error: y[m] = y[m] of run 1"), std::string::npos) << out();
}

// 100 seeded data sets with white noise: the true K and tau inside the
// reported 95 % intervals in 90 to 99 % of them.
TEST_F(IdentOe, IntervalsHoldTheTruthAsOftenAsTheySay) {
  std::mt19937 rng(11);
  const int sets = 100;
  int inside_K = 0, inside_tau = 0;
  for (int s = 0; s < sets; ++s) {
    lag_data(0.05, rng);
    ASSERT_TRUE(run("par K: 1.5\npar tau: 0.5\nident oe K tau -> x")) << err();
    inside_K += std::abs(fit().theta(0) - 2) <= 1.96 * fit().standard_error(0);
    inside_tau += std::abs(fit().theta(1) - 0.3) <= 1.96 * fit().standard_error(1);
    EXPECT_NEAR(fit().rms_residual, 0.05, 0.01);
  }
  std::printf("95 %% intervals holding the truth: K %d/%d, tau %d/%d\n", inside_K, sets, inside_tau, sets);
  EXPECT_GE(inside_K, 90);
  EXPECT_LE(inside_K, 99);
  EXPECT_GE(inside_tau, 90);
  EXPECT_LE(inside_tau, 99);
}

// The motor itself, through its sticking and the saturated drive: 50
// seeded record sets with white noise of 0.01 rad on the angle, each
// fitted from its own least-squares estimates. The reported standard errors
// against the estimates' actual spread: their RMS error about the truth
// within 30 % of the mean standard error (3 standard deviations of that
// ratio's estimate from 50 sets), and the 95 % intervals holding the truth
// in at least 90 % of the sets. (Measured: 49, 49, 50, 49, 49 of 50, and
// RMS errors 0.84 to 0.95 of the standard errors; 50 of 50 happens with a
// probability of 0.077 at a true 95 %, so no upper bound is asserted here:
// the lag's 100 sets above pin both sides.)
TEST_F(IdentOe, MotorIntervalsHoldTheTruthAsOftenAsTheySay) {
  ASSERT_TRUE(run("syst m=dcmotor c=dsc1 sq=square servo\npar amplitude[sq]: 2\npar period[sq]: 4\n"
                  "store u[c] y[m]\nsimu 0 8 0.00390625\nexport out/drive.csv u[c]\n")) << err();
  const interp::Results clean = results();
  const int y = clean.column_of("y[m]");
  ASSERT_GE(y, 0);
  ASSERT_TRUE(run("syst m=dcmotor d=table(out/drive.csv) replay")) << err();
  const double truth[] = {0.8, 3, 0.5, 26, 10};
  std::mt19937 rng(61);
  std::normal_distribution<double> noise(0, 0.01);
  const int sets = kSanitized ? 3 : 50;
  int inside[5] = {0, 0, 0, 0, 0};
  double sum_se[5] = {0, 0, 0, 0, 0}, sum_sq[5] = {0, 0, 0, 0, 0};
  for (int s = 0; s < sets; ++s) {
    interp::Results noisy = clean;
    for (size_t k = 0; k < noisy.rows(); ++k) noisy.data[k * noisy.columns() + static_cast<size_t>(y)] += noise(rng);
    const int data = session().keep(std::move(noisy))->number;
    const std::string from = " from " + std::to_string(data);
    ASSERT_TRUE(run("ident ls dcmotor u -> y[m]" + from + "\nident oe a0 a1 a2 f1 f2 -> y[m]" + from +
                    " start ls")) << err();
    for (int j = 0; j < 5; ++j) {
      inside[j] += std::abs(fit().theta(j) - truth[j]) <= 1.96 * fit().standard_error(j);
      sum_se[j] += fit().standard_error(j);
      sum_sq[j] += std::pow(fit().theta(j) - truth[j], 2);
    }
  }
  for (int j = 0; j < 5; ++j)
    std::printf("%d: rms error %.3g, mean standard error %.3g\n", j, std::sqrt(sum_sq[j] / sets), sum_se[j] / sets);
  std::printf("95 %% intervals holding the truth: a0 %d, a1 %d, a2 %d, f1 %d, f2 %d of %d\n", inside[0],
              inside[1], inside[2], inside[3], inside[4], sets);
  if (kSanitized) GTEST_SKIP() << "the statistics of 50 sets are checked in the Release build";
  for (int j = 0; j < 5; ++j) {
    EXPECT_GE(inside[j], 45) << j;
    const double ratio = std::sqrt(sum_sq[j] / sets) / (sum_se[j] / sets);
    EXPECT_GT(ratio, 0.7) << j;
    EXPECT_LT(ratio, 1.3) << j;
  }
}

TEST_F(IdentOe, ParametersNotNamedStayAtTheirSettings) {
  std::mt19937 rng(3);
  lag_data(0, rng);
  ASSERT_TRUE(run("par tau: 0.6\nident oe tau -> x = x from 1")) << err();
  EXPECT_NEAR(fit().theta(0), 0.3, 1e-7);
  EXPECT_EQ(fit().names, std::vector<std::string>{"tau"});
  EXPECT_EQ(setting("K"), 2);
  // K held at a wrong value: tau absorbs what it can, K stays.
  ASSERT_TRUE(run("par K: 2.2\nident oe tau -> x from 1")) << err();
  EXPECT_EQ(setting("K"), 2.2);
  EXPECT_GT(fit().rms_residual, 0.01);
}

TEST_F(IdentOe, ErrorsNameTheArgumentAndChangeNothing) {
  std::mt19937 rng(5);
  lag_data(0, rng);
  const int runs = results().number;
  auto fails = [&](const std::string& cmd, const std::string& message) {
    EXPECT_FALSE(run(cmd));
    EXPECT_NE(err().find(message), std::string::npos) << cmd << "\n" << err();
  };
  fails("ident oe x -> x", "cmd:1:10: error: 'x' is no parameter");
  fails("ident oe K tau", "cmd:1:15: error: expected '->' and the outputs");
  fails("ident oe -> x", "cmd:1:10: error: expected the parameters to fit before '->'");
  fails("ident oe K -> x = z", "cmd:1:19: error: run 2 has no column 'z'");
  fails("ident oe K -> x=x", "cmd:1:15: error: put blanks around '='");
  fails("ident oe K -> x from 9", "cmd:1:22: error: no kept run numbered 9");
  fails("ident oe K -> x start ls", "cmd:1:17: error: start ls needs ident ls's estimates");
  fails("ident oe K K -> x", "cmd:1:12: error: 'K' is named twice");
  fails("ident oe K: 1 tau -> x", "cmd:1:10: error: expected a parameter's name: the fit starts from the settings");
  fails("ident oe c -> x", "ident oe cannot fit run 2: 'c' does not change the outputs");
  EXPECT_EQ(results().number, runs);
  EXPECT_FALSE(session().identification());
  EXPECT_EQ(setting("c"), 1);
}

}  // namespace
}  // namespace clyde::test
