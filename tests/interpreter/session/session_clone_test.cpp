// Session::clone: a clone carries the loaded model (cloned, not read or
// compiled again) and the settings but no runs, runs bit for bit as the
// original, is independent of it (settings either way, threads at once),
// and refuses when nothing is loaded.
#include <cstdlib>
#include <sstream>
#include <thread>

#include "blocks/registry.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kDecay =
    "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\nOUTPUT x\ndx = -k*x\nk: 2\nx: 1\nEND\n";

// A clone over its own streams, with a command runner like the fixture's.
struct Cloned {
  std::ostringstream out, err;
  std::unique_ptr<interp::Session> session;
  explicit Cloned(const interp::Session& from) : session(from.clone(out, err)) {}
  bool run(const std::string& commands) {
    out.str("");
    err.str("");
    return session->run_commands(std::make_shared<const Source>("clone", commands), false);
  }
  const interp::Results& latest() const { return *session->results(); }
};

class SessionClone : public SessionTest {};

TEST_F(SessionClone, NothingLoadedIsRefusedSayingWhy) {
  try {
    (void)session().clone(std::cout, std::cerr);
    FAIL() << "clone without a model";
  } catch (const UserError& e) {
    std::ostringstream s;
    print(s, e.diagnostics);
    EXPECT_EQ(s.str(), "error: nothing to clone: no system is loaded (load one with syst first)\n");
  }
}

TEST_F(SessionClone, CarriesTheModelAndSettingsButNoRuns) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\npar k: 0.5\ninit x: 3\nstore x\nerror 1e-9\n"
                  "let n = 4\nMACRO twice a\nsimu 0 a\nEND\nsimu 0 1")) << err();
  Cloned c(session());
  // The same checked systems (not read or checked again), a model of its own.
  EXPECT_EQ(c.session->systems(), session().systems());
  ASSERT_NE(c.session->model(), nullptr);
  EXPECT_NE(c.session->model(), session().model());
  EXPECT_EQ(c.session->model()->slot_count(), session().model()->slot_count());
  EXPECT_EQ(c.session->parameters(), session().parameters());
  EXPECT_EQ(c.session->initial_values(), session().initial_values());
  EXPECT_EQ(c.session->store_names(), session().store_names());
  EXPECT_EQ(c.session->settings().rtol, 1e-9);
  EXPECT_EQ(c.session->macro_variable("n"), 4.0);
  EXPECT_EQ(c.session->macro_names(), std::vector<std::string>{"twice"});
  EXPECT_TRUE(c.session->runs().empty());
  EXPECT_FALSE(c.session->run_state().valid);
  EXPECT_FALSE(c.run("simu cont 2"));  // no run of its own to continue
  // Its first run is run 1, and the same run as the original's, bit for bit.
  ASSERT_TRUE(c.run("twice 1")) << c.err.str();
  EXPECT_EQ(c.latest().number, 1);
  EXPECT_EQ(c.latest().names, std::vector<std::string>{"x"});
  EXPECT_EQ(c.latest().time, session().results()->time);
  EXPECT_EQ(c.latest().data, session().results()->data);
}

TEST_F(SessionClone, RunsTheModelLoadedEvenWhenItsFileChangedSince) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nsimu 0 1")) << err();
  const std::vector<double> loaded = session().results()->data;
  // Another equation and another k in the file: a clone does not read it.
  write("decay.t", "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\nOUTPUT x\ndx = k*x\nk: 5\nx: 1\nEND\n");
  Cloned c(session());
  ASSERT_TRUE(c.run("simu 0 1")) << c.err.str();
  EXPECT_EQ(c.latest().data, loaded);
  // Loading again does read it.
  ASSERT_TRUE(c.run("syst decay\nsimu 0 1")) << c.err.str();
  EXPECT_GT(c.latest().data.back(), 100.0);  // e^5
}

TEST_F(SessionClone, SettingsChangedInEitherStayThere) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\npar k: 1")) << err();
  Cloned c(session());
  ASSERT_TRUE(c.run("par k: 3\ninit x: 2\nstore dx\nalgor rkf45")) << c.err.str();
  ASSERT_TRUE(run("par k: 1.5")) << err();
  ASSERT_TRUE(run("disp k x")) << err();
  EXPECT_EQ(out(), "k = 1.5\nx = 1\n");
  EXPECT_EQ(session().store_names(), std::vector<std::string>{});
  ASSERT_TRUE(c.run("disp k x")) << c.err.str();
  EXPECT_EQ(c.out.str(), "k = 3\nx = 2\n");
  EXPECT_NE(c.session->settings().method, session().settings().method);
  // A system loaded in the clone is the clone's only.
  write("other.t", "CONTINUOUS SYSTEM other\nSTATE y\nDER dy\ndy = 1\nEND\n");
  ASSERT_TRUE(c.run("syst other")) << c.err.str();
  EXPECT_EQ(session().model()->systems().size(), 1u);
  EXPECT_EQ(session().model()->systems()[0]->name, "decay");
}

// The thesis arm with the MQValue native block (whose run derives state of
// its own): clones of one session, one a thread, all running at once, each
// give bit for bit what the original gives alone for the same m2.
TEST_F(SessionClone, ClonesInThreadsRunAsTheOriginalAlone) {
  blocks::register_all();
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  ASSERT_TRUE(run("syst ThreeLinkSys MQValue=mq3 ConnectingSys\ninit theta2: -1.5\nstore theta2"))
      << err();
  unsetenv("CLYDE_PATH");
  const std::vector<double> masses = {0.5, 1, 2, 4};
  std::vector<std::vector<double>> alone;
  for (double m : masses) {
    ASSERT_TRUE(run("par m2: " + std::to_string(m) + "\nsimu 0 0.3")) << err();
    alone.push_back(session().results()->data);
  }
  ASSERT_TRUE(run("par m2: 1")) << err();
  std::vector<std::unique_ptr<Cloned>> clones;
  for (size_t k = 0; k < masses.size(); ++k) clones.push_back(std::make_unique<Cloned>(session()));
  std::vector<bool> ok(masses.size());
  std::vector<std::thread> threads;
  for (size_t k = 0; k < masses.size(); ++k)
    threads.emplace_back([&, k] {
      ok[k] = clones[k]->run("par m2: " + std::to_string(masses[k]) + "\nsimu 0 0.3");
    });
  for (std::thread& t : threads) t.join();
  for (size_t k = 0; k < masses.size(); ++k) {
    ASSERT_TRUE(ok[k]) << clones[k]->err.str();
    EXPECT_EQ(clones[k]->latest().data, alone[k]) << "m2 = " << masses[k];
  }
  ASSERT_TRUE(run("disp m2")) << err();
  EXPECT_EQ(out(), "m2 = 1\n");
}

}  // namespace
}  // namespace clyde::test
