// IDENT in a session: the estimates kept in the session and the fit kept as
// a run that export and plot see, imported data giving what the run they
// were exported from gave, the choice of run, and failures that change
// nothing.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "blocks/registry.hpp"
#include "interpreter/ident/identification.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

// The e2e case's system (thesis eq. 6-1 with theta = [0.8 3 0.5 26 10]),
// read from its file so that the two tests drive one system.
std::string motor_data() {
  std::ifstream in(CLYDE_SOURCE_DIR "/tests/e2e/cases/motordata.t", std::ios::binary);
  EXPECT_TRUE(in) << "cannot open tests/e2e/cases/motordata.t";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class IdentCommands : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    write("motordata.t", motor_data());
  }
  const interp::LeastSquaresFit& fit() {
    EXPECT_TRUE(session().identification());
    return session().identification()->fit;
  }
};

TEST_F(IdentCommands, KeepsTheEstimatesAndTheFitAsARun) {
  ASSERT_TRUE(run("syst motordata\nstore u y w\nsimu 0 8 0.00390625\n"
                  "ident ls dcmotor u -> y speed w hold linear")) << err();
  const double truth[] = {0.8, 3, 0.5, 26, 10};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(fit().theta(j), truth[j], 2.5e-3 * truth[j]) << j;
  EXPECT_EQ(fit().samples, 2049);
  EXPECT_EQ(session().identification()->data_run, 1);
  EXPECT_EQ(session().identification()->fit_run, 2);
  EXPECT_NE(out().find("condition number 211"), std::string::npos) << out();
  const interp::Results& r = results();
  EXPECT_EQ(r.number, 2);
  ASSERT_EQ(r.names,
            (std::vector<std::string>{"phi", "phi_hat", "residual", "u", "y", "y_model", "y_error"}));
  EXPECT_EQ(r.rows(), 2049u);
  // phi_hat = X theta, residual = phi - phi_hat, their RMS the one reported;
  // u and y the data's, y_error = y - y_model, the open-loop model from
  // the data's start.
  const interp::Results& data = *session().runs().front().results;
  double ss = 0, es = 0;
  for (size_t k = 0; k < r.rows(); ++k) {
    EXPECT_DOUBLE_EQ(r.at(k, 2), r.at(k, 0) - r.at(k, 1));
    EXPECT_EQ(r.at(k, 3), data.at(k, static_cast<size_t>(data.column_of("u"))));
    EXPECT_EQ(r.at(k, 4), data.at(k, static_cast<size_t>(data.column_of("y"))));
    EXPECT_EQ(r.at(k, 6), r.at(k, 4) - r.at(k, 5));
    ss += r.at(k, 2) * r.at(k, 2);
    es += r.at(k, 6) * r.at(k, 6);
  }
  EXPECT_NEAR(std::sqrt(ss / r.rows()), fit().rms_residual, 1e-12);
  EXPECT_EQ(r.at(0, 5), 0);
  EXPECT_NE(out().find("open loop (u linear hold, from y = 0, speed 0): y - y_model rms " +
                       interp::format_number(std::sqrt(es / r.rows()), 3)),
            std::string::npos)
      << out();
  ASSERT_TRUE(run("export out/fit.csv phi_hat\nplot phi phi_hat\nident")) << err();
  EXPECT_EQ(read("out/fit.csv").substr(0, 10), "t,phi_hat\n");
  EXPECT_NE(out().find("  a0         0.8002821"), std::string::npos) << out();
}

// Exported with 17 digits and read back through import, sampled at its own
// times: the same numbers, so the same estimates.
TEST_F(IdentCommands, ImportedDataGiveWhatTheirRunGave) {
  ASSERT_TRUE(run("syst motordata\nstore u y w\nsimu 0 8 0.00390625\nexport out/m.csv u y w\n"
                  "ident ls dcmotor u -> y hold linear")) << err();
  const Eigen::VectorXd direct = fit().theta;
  ASSERT_TRUE(run("syst meas=out/m.csv\nstore u y w\nsimu 0 8 0.00390625\n"
                  "ident ls dcmotor u -> y hold linear")) << err();
  EXPECT_LT((fit().theta - direct).cwiseAbs().maxCoeff(), 1e-12 * direct.cwiseAbs().maxCoeff())
      << fit().theta.transpose() << "\n" << direct.transpose();
}

TEST_F(IdentCommands, TheLatestSimulationUnlessFromNamesARun) {
  ASSERT_TRUE(run("syst motordata\nstore u y w\nsimu 0 8 0.00390625\npar a2: 0\nsimu\n"
                  "ident ls dcmotor u -> y speed w hold linear")) << err();
  EXPECT_EQ(session().identification()->data_run, 2);
  EXPECT_NEAR(fit().theta(2), 0, 2e-3);
  // The ident run (3) is now the latest; the default still takes run 2.
  ASSERT_TRUE(run("ident ls dcmotor u -> y speed w hold linear from 1")) << err();
  EXPECT_EQ(session().identification()->data_run, 1);
  EXPECT_NEAR(fit().theta(2), 0.5, 2e-3);
  ASSERT_TRUE(run("ident ls dcmotor u -> y speed w hold linear")) << err();
  EXPECT_EQ(session().identification()->data_run, 2);
}

TEST_F(IdentCommands, AFailureChangesNothing) {
  ASSERT_TRUE(run("syst motordata\nstore u y w\nsimu 0 8 0.00390625\nident ls dcmotor u -> y")) << err();
  const auto kept = session().identification();
  const size_t runs = session().runs().size();
  EXPECT_FALSE(run("ident ls dcmotor u -> y fix a0 a1 a2 f1 f2"));
  EXPECT_NE(err().find("cmd:1:1: error: cannot identify from run 1: every parameter is fixed"), std::string::npos)
      << err();
  EXPECT_FALSE(run("ident ls dcmotor u -> y fix a9"));
  EXPECT_NE(err().find("cmd:1:29: error: 'a9' is no parameter of dcmotor"), std::string::npos) << err();
  EXPECT_FALSE(run("ident ls dcmotor u -> v"));
  EXPECT_NE(err().find("cmd:1:23: error: run 1 has no column 'v'"), std::string::npos) << err();
  EXPECT_EQ(session().identification(), kept);
  EXPECT_EQ(session().runs().size(), runs);
}

// Estimates that are no motor are fitted and kept, but not simulated: the
// line says why, and the run has no open-loop columns.
TEST_F(IdentCommands, EstimatesThatAreNoMotorAreNotSimulatedOpenLoop) {
  ASSERT_TRUE(run("syst motordata\nstore u y w\nsimu 0 8 0.00390625\n"
                  "ident ls dcmotor u -> y speed w hold linear fix a0: -1")) << err();
  EXPECT_NE(out().find("open loop: not simulated: a0 = -1 is no inertia (a0 > 0 is needed)\n"), std::string::npos)
      << out();
  EXPECT_EQ(results().names, (std::vector<std::string>{"phi", "phi_hat", "residual"}));
  // A fit's run is no data for another fit.
  EXPECT_FALSE(run("ident ls dcmotor u -> y from 2"));
  EXPECT_NE(err().find("run 2 is a fit (ident ls dcmotor u -> y of run 1), not data"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
