// The clyde prompt on a pseudo-terminal: completion of commands, variables
// and file names, history across sessions, a mistyped command that changes
// nothing, Ctrl-C stopping a long simulation but keeping its results, and
// Ctrl-D leaving.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "tests/e2e/pty_runner.hpp"

namespace clyde::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCtrlC = "\x03";
constexpr const char* kCtrlD = "\x04";
constexpr const char* kUp = "\x1b[A";

class ClydeRepl : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/clyde_prompt_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    std::ofstream(dir_ / "decay.t") << "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\ndx = -k*x\n"
                                       "k: 2\nx: 1\nEND\n";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Waits for `marker`, printed by the last command typed, then for the
  // prompt after it: only then is the reader waiting for keys (a prompt seen
  // earlier may be a redraw of an older one).
  static void settle(PtyProcess& p, const char* marker) {
    EXPECT_TRUE(p.expect(marker)) << p.printable_output();
    EXPECT_TRUE(p.expect("> ")) << p.printable_output();
  }
  std::unique_ptr<PtyProcess> start() {
    PtyOptions o;
    o.cwd = dir_;
    o.env = {{"CLYDE_HISTORY", (dir_ / "history").string()}, {"HOME", dir_.string()},
             {"CLYDE_PLOT", "none"}, {"CLYDE_PATH", ""}};
    auto p = std::make_unique<PtyProcess>(std::vector<std::string>{CLYDE_BINARY}, o);
    // A start-up line at an interactive prompt only (the golden tests,
    // piped or batch, have none).
    EXPECT_TRUE(p->expect("Clyde 0.1 \u2014 help for commands, stop to leave")) << p->printable_output();
    EXPECT_TRUE(p->expect("> ")) << p->printable_output();
    return p;
  }
  fs::path dir_;
};

TEST_F(ClydeRepl, TabCompletesCommandsVariablesAndFiles) {
  auto p = start();
  // The line is redrawn as it completes; what it became shows in its effect.
  p->type("sy\tdec\t\rpar k\r");
  ASSERT_TRUE(p->expect("k: 2")) << p->printable_output();
  p->type("disp d\t\r");  // dx is the only variable starting with d
  ASSERT_TRUE(p->expect("dx = (not computed yet; run simu)")) << p->printable_output();
  p->type("par k[d\t\r");  // the loaded systems after '['
  ASSERT_TRUE(p->expect("k: 2")) << p->printable_output();
  p->type("stop\r");
  EXPECT_EQ(p->wait_exit(), std::optional<int>(0)) << p->printable_output();
}

TEST_F(ClydeRepl, HistoryComesBackInTheNextSession) {
  {
    auto p = start();
    p->type("syst decay\rwrite 'loaded'\r");
    settle(*p, "loaded");
    p->type(kCtrlD);
    EXPECT_EQ(p->wait_exit(), std::optional<int>(0)) << p->printable_output();
  }
  auto p = start();
  p->type(kUp);  // the last line typed, then the one before it
  ASSERT_TRUE(p->expect("write 'loaded'")) << p->printable_output();
  p->type(kUp);
  ASSERT_TRUE(p->expect("syst decay")) << p->printable_output();
  p->type("\rpar k\r");
  settle(*p, "k: 2");
  p->type(kCtrlD);
  EXPECT_EQ(p->wait_exit(), std::optional<int>(0));
}

TEST_F(ClydeRepl, AMistakeChangesNothingAndTheSessionGoesOn) {
  auto p = start();
  p->type("syst decay\rpar k: 3\rsimmu 0 1\r");
  ASSERT_TRUE(p->expect("unknown command 'simmu' (did you mean 'simu'?)")) << p->printable_output();
  p->type("par k\r");
  ASSERT_TRUE(p->expect("k: 3")) << p->printable_output();
  p->type("stop\r");
  EXPECT_EQ(p->wait_exit(), std::optional<int>(1));  // an error happened in the session
}

TEST_F(ClydeRepl, CtrlCStopsALongRunAndKeepsItsResults) {
  auto p = start();
  p->type("syst decay\ralgor rk4 1e-5\rsimu 0 1000000 1\r");
  p->drain(std::chrono::milliseconds(700));  // long enough for the progress bar
  p->type(kCtrlC);
  ASSERT_TRUE(p->expect("simu: interrupted at t = ")) << p->printable_output();
  ASSERT_TRUE(p->expect("> "));
  p->type("export part.csv\r");
  ASSERT_TRUE(p->expect("> "));
  p->type("stop\r");
  EXPECT_TRUE(p->wait_exit().has_value());
  std::ifstream in(dir_ / "part.csv");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str().substr(0, 8), "t,x,dx\n0") << s.str().substr(0, 100);
  EXPECT_NE(p->output().find("s left"), std::string::npos) << "the progress bar";
}

TEST_F(ClydeRepl, AMacroTypedAtThePromptGetsAContinuationPrompt) {
  auto p = start();
  p->type("macro twice\r");
  ASSERT_TRUE(p->expect("...> ")) << p->printable_output();
  p->type("write 'one'\r");
  ASSERT_TRUE(p->expect("...> "));
  p->type("end\rtwice\r");
  settle(*p, "one");
  p->type(kCtrlD);
  EXPECT_EQ(p->wait_exit(), std::optional<int>(0));
}

}  // namespace
}  // namespace clyde::test
