// Every input the fuzzers once failed on, replayed in the ordinary builds
// (Release, AddressSanitizer) through the same harnesses as the fuzz
// targets: regressions/parse/* through the parser harness,
// regressions/session/* and session-long/* through the session harness. Each file is its own
// test case, named after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/parse_harness.hpp"
#include "tests/fuzz/session_harness.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(CLYDE_SOURCE_DIR) / "tests/fuzz/regressions";

std::vector<fs::path> inputs(const std::string& kind) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(kRegressions / kind))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string test_name(const testing::TestParamInfo<fs::path>& info) {
  std::string n = info.param.filename().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

class ParseRegression : public testing::TestWithParam<fs::path> {};
class SessionRegression : public testing::TestWithParam<fs::path> {};

TEST_P(ParseRegression, Survives) {
  const std::string b = bytes(GetParam());
  clyde::fuzz::run_parse_input(reinterpret_cast<const uint8_t*>(b.data()), b.size());
}

// A regression also ends on its own: none of them asks for long work, so
// needing the watchdog means a command hangs again (as `for` once did on a
// step too small to change its variable).
TEST_P(SessionRegression, SurvivesAndEndsOnItsOwn) {
  const std::string b = bytes(GetParam());
  EXPECT_TRUE(clyde::fuzz::run_session_input(reinterpret_cast<const uint8_t*>(b.data()), b.size()))
      << "interrupted after its CPU budget";
}

// Inputs that use up their budget, whose failure needed the watchdog's
// interrupt (regressions/session-long): they must survive it.
class LongSessionRegression : public testing::TestWithParam<fs::path> {};
TEST_P(LongSessionRegression, SurvivesTheInterrupt) {
  const std::string b = bytes(GetParam());
  (void)clyde::fuzz::run_session_input(reinterpret_cast<const uint8_t*>(b.data()), b.size());
}

INSTANTIATE_TEST_SUITE_P(Fuzz, ParseRegression, testing::ValuesIn(inputs("parse")), test_name);
INSTANTIATE_TEST_SUITE_P(Fuzz, SessionRegression, testing::ValuesIn(inputs("session")), test_name);
INSTANTIATE_TEST_SUITE_P(Fuzz, LongSessionRegression, testing::ValuesIn(inputs("session-long")), test_name);

// The harness must keep the fuzzer inside its scratch directory: a line
// that names a path with a file command is not run.
TEST(SessionHarness, WritesOnlyInItsScratchDirectory) {
  const fs::path& dir = clyde::fuzz::prepare_session_fixture();
  const fs::path outside = dir.parent_path() / (dir.filename().string() + "-outside.csv");
  const std::string input = "syst decay\nsimu 0 1\nexport ../" + outside.filename().string() +
                            "\nexport inside.csv\n";
  EXPECT_TRUE(clyde::fuzz::run_session_input(reinterpret_cast<const uint8_t*>(input.data()), input.size()));
  EXPECT_FALSE(fs::exists(outside));
  EXPECT_TRUE(fs::exists(dir / "inside.csv"));
}

// A macro that loops for ever is stopped by the watchdog, as Ctrl-C would
// stop it, and the lines after it are not run.
TEST(SessionHarness, InterruptsAnEndlessMacro) {
  const fs::path& dir = clyde::fuzz::prepare_session_fixture();
  const std::string input =
      "syst decay\nsimu 0 1\nMACRO spin\nlabel top\ngoto top\nEND\nspin\nexport after.csv\n";
  EXPECT_FALSE(clyde::fuzz::run_session_input(reinterpret_cast<const uint8_t*>(input.data()), input.size()));
  EXPECT_FALSE(fs::exists(dir / "after.csv"));
}

}  // namespace
