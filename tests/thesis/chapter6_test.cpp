// Thesis chapter 6 end to end: scripts/thesis/ch6.t runs through the clyde
// binary and the estimates it prints for every case are pinned (seven
// digits, as printed), so that they cannot change silently, and checked
// against the claims docs/reproduction.md makes: the section 6.2.3 test
// recovers theta = [0.8 3 0.5 26 10] where the motor neither sticks long
// nor is driven beyond its record, the amplifier beyond the recorded
// limits takes a0 and a1 low, sticking spoils a2, and the open-loop model
// stays near the data it was fitted to.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/thesis/thesis_script.hpp"

namespace clyde::test {
namespace {

namespace fs = std::filesystem;

struct Fit {
  std::array<double, 5> theta{};
  std::array<double, 5> standard_error{};
  double open_loop_rms = NAN;
};

// Per case (its tag), the five-parameter fit, the output-error fit started
// from it (ch6_oe), then the least-squares fit with a2 = 0.
struct Case {
  Fit free, oe, a2_fixed;
};

std::map<std::string, Case> run_chapter6(fs::path& work) {
  const std::string text = run_script("ch6", work);
  std::map<std::string, Case> cases;
  std::string tag = "";
  int fit = -1;
  bool oe = false;
  std::istringstream lines(text);
  const char* names[] = {"a0", "a1", "a2", "f1", "f2"};
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("case ", 0) == 0) {
      tag = line.substr(5, line.find(':') - 5);
      fit = -1;
    } else if (line.rfind("measured data:", 0) == 0) {
      tag = "import";
      fit = -1;
    } else if (line.rfind("ident least squares", 0) == 0) {
      ++fit;
      oe = false;
    } else if (line.rfind("ident output error", 0) == 0) {
      oe = true;
    } else if (!tag.empty() && fit >= 0 && fit < 2) {
      Fit& f = oe ? cases[tag].oe : fit == 0 ? cases[tag].free : cases[tag].a2_fixed;
      for (size_t j = 0; j < 5; ++j)
        if (line.rfind(std::string("  ") + names[j] + " ", 0) == 0) {
          char* end = nullptr;
          f.theta[j] = std::strtod(line.c_str() + 4, &end);
          f.standard_error[j] = std::strtod(end, nullptr);  // 0 for "(fixed)"
        }
      if (const size_t at = line.find("y_model rms "); line.rfind("open loop", 0) == 0 && at != std::string::npos)
        f.open_loop_rms = std::strtod(line.c_str() + at + 12, nullptr);
    }
  }
  return cases;
}

void expect_estimates(const Fit& f, std::array<double, 5> pinned, double rms, const std::string& what) {
  for (size_t j = 0; j < 5; ++j) EXPECT_NEAR(f.theta[j], pinned[j], 1e-6 * std::fabs(pinned[j]) + 1e-12) << what << " " << j;
  if (!std::isnan(rms)) {
    EXPECT_NEAR(f.open_loop_rms, rms, 5e-3 * rms) << what;
  }
}

TEST(ThesisScripts, Chapter6EstimatesPerCase) {
  fs::path work;
  const std::map<std::string, Case> c = run_chapter6(work);
  ASSERT_EQ(c.size(), 10u);
  // Section 6.2.3's test, with the record the motor's drive.
  expect_estimates(c.at("kp100").free, {0.8007907, 2.993462, 0.6465172, 26.38824, 9.643279}, 0.233, "kp100");
  expect_estimates(c.at("kp200").free, {0.8005259, 3.002693, 0.5012164, 25.88057, 9.938078}, 0.0232, "kp200");
  expect_estimates(c.at("kp300").free, {0.7999602, 2.976779, 0.5348902, 26.27422, 10.19676}, 0.0308, "kp300");
  expect_estimates(c.at("kp100").a2_fixed, {0.7902459, 2.970357, 0, 26.72423, 10.01866}, 0.283, "kp100 a2 = 0");
  expect_estimates(c.at("kp200").a2_fixed, {0.7953987, 3.066246, 0, 25.0433, 9.071373}, 0.0923, "kp200 a2 = 0");
  expect_estimates(c.at("kp300").a2_fixed, {0.7946553, 3.040757, 0, 25.38988, 9.227747}, 0.0674, "kp300 a2 = 0");
  // A motor whose a2 is 0, fitted free and with a2 = 0.
  expect_estimates(c.at("a2zero").free, {0.8025439, 2.985233, 0.154925, 26.43696, 9.726994}, 0.284, "a2zero");
  expect_estimates(c.at("a2zero").a2_fixed, {0.8000127, 2.979847, 0, 26.51538, 9.814647}, 0.299, "a2zero a2 = 0");
  // The amplifier beyond the recorded limits.
  expect_estimates(c.at("amp100").free, {0.7860535, 2.802942, 0.5438509, 26.98797, 10.02943}, 0.27, "amp100");
  expect_estimates(c.at("amp200").free, {0.7805103, 2.799678, 0.8559441, 26.24035, 10.36344}, 0.076, "amp200");
  expect_estimates(c.at("amp300").free, {0.7721247, 2.811233, 0.5708162, 26.20688, 10.18846}, 0.111, "amp300");
  // The amplifier's offset in the drive only: f1 up and f2 down by about
  // 8.36 (the offset in units of u).
  expect_estimates(c.at("offset").free, {0.8179014, 3.105129, 1.504966, 33.62982, -1.156418}, 0.385, "offset");
  EXPECT_NEAR(c.at("offset").free.theta[3] - c.at("kp100").free.theta[3], 8.36, 1.5);
  EXPECT_NEAR(c.at("kp100").free.theta[4] - c.at("offset").free.theta[4], 8.36, 3);
  // Sticking, and the imported noisy measurement.
  expect_estimates(c.at("stick").free, {0.8484827, 2.533969, 5.518899, 29.43283, 12.59008}, 0.198, "stick");
  expect_estimates(c.at("import").free, {0.8066748, 2.948005, 0.8904443, 27.11599, 10.18459}, 0.305, "import");
  expect_estimates(c.at("stick").a2_fixed, {0.7785812, 2.785702, 0, 27.23997, 10.83629}, 0.0887, "stick a2 = 0");
  expect_estimates(c.at("import").a2_fixed, {0.7923277, 2.930684, 0, 27.4015, 10.47217}, 0.455, "import a2 = 0");

  // What docs/reproduction.md says of them: at Kp = 200 and 300 every
  // parameter but a2 within 2 % of the truth.
  const std::array<double, 5> truth = {0.8, 3, 0.5, 26, 10};
  for (const char* tag : {"kp200", "kp300"})
    for (size_t j : {0u, 1u, 3u, 4u}) EXPECT_NEAR(c.at(tag).free.theta[j], truth[j], 0.02 * truth[j]) << tag << j;
  // The amplifier's 4 % beyond the record: a0 2-4 % low, a1 6-7 % low, at
  // every gain (the saturated steps are where the motor accelerates).
  for (const char* tag : {"amp100", "amp200", "amp300"}) {
    EXPECT_LT(c.at(tag).free.theta[0], 0.99 * truth[0]) << tag;
    EXPECT_LT(c.at(tag).free.theta[1], 0.95 * truth[1]) << tag;
  }
  // Long sticking: a2 ten times too large, and fixing it at 0 helps.
  EXPECT_GT(c.at("stick").free.theta[2], 5 * truth[2]);
  EXPECT_LT(c.at("stick").a2_fixed.open_loop_rms, c.at("stick").free.open_loop_rms);

  // The output-error fits from those estimates: the model structure is the
  // simulated motor's, so where the record is its drive they find the
  // truth (to the solver's tolerance: the replay takes the record's steps);
  // where the amplifier gave more than the record they cannot.
  for (const char* tag : {"kp100", "kp200", "kp300", "stick"})
    for (size_t j = 0; j < 5; ++j) EXPECT_NEAR(c.at(tag).oe.theta[j], truth[j], 1e-6 * truth[j]) << tag << " oe " << j;
  // The motor whose a2 is 0 sits on the edge of dcmotor's range (a2 >= 0).
  expect_estimates(c.at("a2zero").oe, {0.7999944, 2.99804, 1.682364e-06, 26.03043, 10.03163}, NAN, "a2zero oe");
  expect_estimates(c.at("amp100").oe, {0.7722419, 2.708428, 0.2566421, 27.32359, 11.17753}, NAN, "amp100 oe");
  expect_estimates(c.at("amp200").oe, {0.7682506, 2.871087, 0.6338074, 25.50344, 9.790103}, NAN, "amp200 oe");
  expect_estimates(c.at("amp300").oe, {0.7618566, 2.686985, 0.4541605, 28.49979, 12.71816}, NAN, "amp300 oe");
  expect_estimates(c.at("import").oe, {0.8000207, 2.999978, 0.4999784, 25.99998, 9.999824}, NAN, "import oe");
  // With noise, the truth within the 95 % intervals the fit reports.
  for (size_t j = 0; j < 5; ++j)
    EXPECT_LT(std::fabs(c.at("import").oe.theta[j] - truth[j]), 1.96 * c.at("import").oe.standard_error[j]) << j;
  for (const char* f : {"ch6_kp100.svg", "ch6_kp300.csv", "ch6_amp300.svg", "ch6_stick.svg", "ch6_measured.csv",
                        "ch6_import.svg"})
    EXPECT_TRUE(fs::exists(work / "out/thesis" / f)) << f;
  fs::remove_all(work);
}

}  // namespace
}  // namespace clyde::test
