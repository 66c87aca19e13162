// IDENT OE with the Jacobian from CVODES forward sensitivities: a damped
// oscillator's k and c fitted to noisy data the same by sensitivities as
// by differences of simulations, with fewer simulations; the fallback to
// differences chosen and reported for a model with a DISCRETE system and
// for the motor's events; `jacobian sens` refused where it cannot be had.
#include <cmath>
#include <random>
#include <string>

#include "blocks/registry.hpp"
#include "interpreter/ident/identification.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kOsc =
    "CONTINUOUS SYSTEM osc\nSTATE x v\nDER dx dv\nOUTPUT y\ndx = v\ndv = -k*x - c*v\ny = x\n"
    "k: 4\nc: 0.5\nx: 1\nEND\n";
constexpr const char* kCount =
    "DISCRETE SYSTEM cnt\nSTATE n\nNEW nn\nTIME t\nTSAMP ts\nnn = n + 1\nts = t + 0.25\nEND\n";

class IdentOeSens : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    write("osc.t", kOsc);
    write("cnt.t", kCount);
  }
  const interp::LeastSquaresFit& fit() { return session().identification()->fit; }
  // The oscillator's y over 6 s at 50 Hz with seeded noise, kept as run 2.
  void noisy_data(const std::string& systems) {
    ASSERT_TRUE(run("syst " + systems + "\nerror 1e-9\nstore y\nsimu 0 6 0.02\n")) << err();
    interp::Results noisy = results();
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0, 0.01);
    for (double& v : noisy.data) v += noise(rng);
    session().keep(std::move(noisy));
  }
  // "N simulations" and "M with sensitivities" of the last report (std::regex
  // draws a false maybe-uninitialized from GCC 12 in the sanitised build).
  std::pair<int, int> simulations() {
    const std::string text = out();
    auto number_before = [&](const std::string& what) {
      const size_t at = text.find(what);
      if (at == std::string::npos) return -1;
      const size_t from = text.find_last_not_of("0123456789", at - 1) + 1;
      return std::stoi(text.substr(from, at - from));
    };
    const int sens = number_before(" with sensitivities");
    return {number_before(" simulations"), sens < 0 ? 0 : sens};
  }
};

TEST_F(IdentOeSens, SensitivitiesAndDifferencesFindTheSameEstimates) {
  noisy_data("osc");
  ASSERT_TRUE(run("par k: 3\npar c: 0.9\nident oe k c -> y from 2")) << err();
  EXPECT_NE(out().find("Jacobian from CVODES forward sensitivities (2 parameters"), std::string::npos) << out();
  const Eigen::VectorXd by_sens = fit().theta, se = fit().standard_error;
  const auto [sims_sens, sens_runs] = simulations();
  ASSERT_TRUE(run("par k: 3\npar c: 0.9\nident oe k c -> y from 2 jacobian diff")) << err();
  EXPECT_NE(out().find("central differences of whole simulations (step 0.001 relative), not CVODES "
                       "sensitivities: jacobian diff asked for it"),
            std::string::npos)
      << out();
  const Eigen::VectorXd by_diff = fit().theta;
  const auto [sims_diff, none] = simulations();
  EXPECT_EQ(none, 0);
  for (int j = 0; j < 2; ++j) {
    // The same minimum, far inside the noise's standard error.
    EXPECT_NEAR(by_sens(j), by_diff(j), 0.01 * se(j)) << j;
    // And the truth within 3 standard errors.
    EXPECT_NEAR(by_sens(j), j == 0 ? 4.0 : 0.5, 3 * se(j)) << j;
  }
  EXPECT_GT(se(0), 0);
  // Each sensitivity run replaces 2n = 4 simulations.
  EXPECT_GT(sens_runs, 0);
  EXPECT_LT(sims_sens + sens_runs, sims_diff) << sims_sens << " + " << sens_runs << " against " << sims_diff;
}

TEST_F(IdentOeSens, ADiscreteSystemFallsBackToDifferences) {
  noisy_data("osc cnt");
  ASSERT_TRUE(run("par k: 3\npar c: 0.9\nident oe k c -> y from 2")) << err();
  EXPECT_NE(out().find("Jacobian by central differences of whole simulations (step 0.001 relative), not "
                       "CVODES sensitivities: DISCRETE SYSTEM cnt samples (its values jump at its samples)"),
            std::string::npos)
      << out();
  EXPECT_NEAR(fit().theta(0), 4, 3 * fit().standard_error(0));
  EXPECT_FALSE(run("ident oe k c -> y from 2 jacobian sens"));
  EXPECT_NE(err().find("cmd:1:35: error: no sensitivities for this model: DISCRETE SYSTEM cnt samples"),
            std::string::npos)
      << err();
}

TEST_F(IdentOeSens, TheMotorsEventsRefuseSensitivities) {
  ASSERT_TRUE(run("syst m=dcmotor\nstore y[m]\nsimu 0 1 0.01")) << err();
  EXPECT_FALSE(run("ident oe a1 -> y[m] from 1 jacobian sens"));
  EXPECT_NE(err().find("no sensitivities for this model: block m has events (the sensitivities would jump at them)"),
            std::string::npos)
      << err();
}

TEST_F(IdentOeSens, AnOptionWithoutItsChoiceIsAnError) {
  noisy_data("osc");
  EXPECT_FALSE(run("ident oe k c -> y from 2 jacobian exact"));
  EXPECT_NE(err().find("cmd:1:35: error: expected 'sens' or 'diff' after 'jacobian'"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
