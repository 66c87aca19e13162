// End to end: each chapter-3 figure script runs through the clyde binary and
// its CSV is compared with the independent reference trajectories
// (tests/data/reference/ch3, computed with SciPy's DOP853 at rtol 1e-10);
// threelink_native.t and ch5.t run too, and what they print is checked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/run_process.hpp"

namespace {

namespace fs = std::filesystem;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Table read_csv(const fs::path& p) {
  Table t;
  std::ifstream in(p);
  std::string line;
  if (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) t.header.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

int run_clyde(const fs::path& cwd, const std::vector<std::string>& args) {
  std::vector<std::string> a = {CLYDE_BINARY};
  a.insert(a.end(), args.begin(), args.end());
  return clyde::test::run_process(cwd, a, "/dev/null", (cwd / "stdout.txt").string(),
                                  (cwd / "stderr.txt").string());
}

struct Case {
  const char* name;
  double trusted_until;  // the reference is chaotic beyond this time
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Runs scripts/thesis/NAME.t in a fresh directory; returns what it printed.
std::string run_thesis_script(const std::string& name, fs::path& work) {
  work = fs::temp_directory_path() / ("clyde-script-" + name + "-" + std::to_string(getpid()));
  fs::create_directories(work);
  const fs::path script = fs::path(CLYDE_SOURCE_DIR) / "scripts/thesis" / (name + ".t");
  EXPECT_EQ(run_clyde(work, {script.string()}), 0);
  std::ifstream in(work / "stdout.txt");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class Figure : public ::testing::TestWithParam<Case> {};

TEST_P(Figure, MatchesTheIndependentReference) {
  const Case c = GetParam();
  fs::path work;
  run_thesis_script(c.name, work);
  if (HasFailure()) return;
  const Table got = read_csv(work / "out/thesis" / (std::string(c.name) + ".csv"));
  const Table ref = read_csv(fs::path(CLYDE_SOURCE_DIR) / "tests/data/reference/ch3" /
                             ("ch3_" + std::string(c.name) + ".csv"));
  ASSERT_EQ(got.header, ref.header);
  ASSERT_EQ(got.rows.size(), ref.rows.size());
  double angles = 0, rates = 0;
  for (size_t i = 0; i < ref.rows.size(); ++i) {
    ASSERT_NEAR(got.rows[i][0], ref.rows[i][0], 1e-12);
    if (ref.rows[i][0] > c.trusted_until) break;
    for (size_t j = 1; j < ref.header.size(); ++j) {
      double& worst = j <= 3 ? angles : rates;
      worst = std::max(worst, std::fabs(got.rows[i][j] - ref.rows[i][j]));
    }
  }
  // Over the trusted window the angles agree to 1e-6 rad. The rates spike
  // where the waist's inertia nearly vanishes (Figs 3.8, 3.12, 3.13); there
  // the reference itself is good to about 1e-5 rad/s (tightening Clyde's
  // tolerance further stops changing the difference).
  EXPECT_LT(angles, 1e-6) << c.name;
  EXPECT_LT(rates, 2e-5) << c.name;
  fs::remove_all(work);
}

INSTANTIATE_TEST_SUITE_P(Chapter3, Figure,
                         ::testing::Values(Case{"fig3_5", 10}, Case{"fig3_6", 10}, Case{"fig3_7", 10},
                                           Case{"fig3_8", 6.8}, Case{"fig3_9", 10},
                                           Case{"fig3_10", 10}, Case{"fig3_11", 10},
                                           Case{"fig3_12", 2.7}, Case{"fig3_13", 10}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Figure, TheWeightlessCaseMatchesItsReference) {
  // Fig 3.11's twin: G = 0, tau = (0.1, 0, 0), which Fig 3.11 must equal.
  const fs::path work = fs::temp_directory_path() / ("clyde-fig-g0-" + std::to_string(getpid()));
  fs::create_directories(work);
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  ASSERT_EQ(run_clyde(work, {"-e", "thesis_arm 0.5", "-e", "par G: 0", "-e", "par torque1: 0.1",
                             "-e", "simu 0 10 0.01", "-e", "export g0.csv"}),
            0);
  unsetenv("CLYDE_PATH");
  const Table got = read_csv(work / "g0.csv");
  const Table ref = read_csv(fs::path(CLYDE_SOURCE_DIR) / "tests/data/reference/ch3/ch3_fig3_11_refG0.csv");
  ASSERT_EQ(got.rows.size(), ref.rows.size());
  for (size_t i = 0; i < ref.rows.size(); ++i)
    for (size_t j = 1; j < ref.header.size(); ++j) ASSERT_NEAR(got.rows[i][j], ref.rows[i][j], 1e-6);
  fs::remove_all(work);
}

TEST(ThesisScripts, ThreeLinkNativeAgreesWithTheListingsInEveryCase) {
  fs::path work;
  const std::string text = run_thesis_script("threelink_native", work);
  int cases = 0;
  for (size_t at = text.find("worst = "); at != std::string::npos;
       at = text.find("worst = ", at + 1), ++cases)
    EXPECT_LT(std::strtod(text.c_str() + at + 8, nullptr), 1e-7)
        << "case " << cases + 1 << " of\n" << text;
  EXPECT_EQ(cases, 9) << text;
  fs::remove_all(work);
}

TEST(ThesisScripts, Chapter5MeasuresEachFrequencyTwoWays) {
  // Every transient printed by ch5.t (its linearised omega1, then
  // "freq ey: ... spectral peak F rad/s" from the end point) must agree,
  // from n = 2 up to the damped n = 64.
  fs::path work;
  const std::string text = run_thesis_script("ch5", work);
  std::vector<double> linearised;
  std::istringstream lines(text);
  double omega1 = NAN;
  for (std::string line; std::getline(lines, line);) {
    // "omega1 = W" (disp) or "n = N omega1 = W rad/s" (write).
    if (const size_t at = line.find("omega1 = "); at != std::string::npos) {
      omega1 = std::strtod(line.c_str() + at + 9, nullptr);
    } else if (line.rfind("freq ey: ", 0) == 0 && !std::isnan(omega1)) {
      const size_t peak = line.find("spectral peak ");
      ASSERT_NE(peak, std::string::npos) << line;
      EXPECT_NEAR(std::strtod(line.c_str() + peak + 14, nullptr), omega1, 1e-4 * omega1) << line;
      linearised.push_back(omega1);
      omega1 = NAN;
    }
  }
  // n = 2, 2 (eq. 4-38a), 3, 4 undamped; n = 8, 16, 32, 64 damped.
  ASSERT_EQ(linearised.size(), 8u) << text;
  for (size_t i = 5; i < linearised.size(); ++i) EXPECT_GT(linearised[i], linearised[i - 1]);
  EXPECT_NEAR(linearised.back(), 141.663, 1e-3);
  for (const char* f : {"ch5_n2.csv", "ch5_n2.svg", "ch5_n2a.svg", "ch5_n3.svg", "ch5_n4.svg"})
    EXPECT_TRUE(fs::exists(work / "out/thesis" / f)) << f;
  fs::remove_all(work);
}

}  // namespace
