// Model::clone over every kind of native block: a clone runs bit for bit as
// the original, also while both run at once in two threads (each block's
// per-run state is its own), and a block's clone is of the block's own class.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>
#include <typeinfo>

#include "blocks/registry.hpp"
#include "interpreter/run/simulator.hpp"
#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::Results;
using interp::RunRequest;
using interp::RunState;
using interp::Simulator;

struct Case {
  const char* name;
  const char* commands;  // loads the model and sets what it needs
  double t1;
};

// Each kind of block at least once, driven so that its per-run state
// matters: sampled sources and controllers, a motor that sticks, tables.
const Case kCases[] = {
    {"arm", "syst arm\ninit q2: -1.5", 0.5},
    {"arm_mq", "syst arm(mq)\ninit q2: -1.5", 0.5},
    {"mq3", "syst ThreeLinkSys MQValue=mq3 ConnectingSys", 0.3},
    {"springbeam", "syst springbeam(2)\npar tau1: 1", 0.2},
    {"beam_exact", "syst beam=beam_exact\npar tau: 1", 0.2},
    {"beam_modal", "syst beam=beam_modal\npar tau: 1", 0.2},
    {"beam_ritz", "syst beam_ritz(2)\npar tau: 1", 0.2},
    {"beam_springs", "syst beam_springs(3)\npar tau: 1", 0.2},
    {"dcmotor", "syst m=dcmotor motor_loop", 1},
    {"tf", "syst g=tf(1 2, 1 3 2) src_lag src=step drive_g", 2},
    {"ss", "syst g=ss(0 1; -5 -2, 0; 1, 1 0, 0) src_lag src=sine drive_g", 2},
    {"square", "syst src_lag src=square src_drive\npar duty: 0.3", 2.5},
    {"pulse", "syst src_lag src=pulse src_drive", 2.5},
    {"ramp", "syst src_lag src=ramp src_drive", 2.5},
    {"prbs", "syst src_lag src=prbs src_drive\npar tbit: 0.1", 2.5},
    {"noise", "syst src_lag src=noise src_drive\npar h: 0.05", 2.5},
    {"table", "syst src_lag src=table(src_table.csv) src_drive", 1},
    {"import", "syst src_lag src=src_table.csv drive_import", 1},
    {"dsc1", "syst dsc_plant_a dsc_plant_b dsc_ref c=dsc1 sq=square dsc_loops\npar tstart[sq]: 0.001", 1},
};

class Clone : public SessionTest, public ::testing::WithParamInterface<Case> {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    const std::string src = CLYDE_SOURCE_DIR;
    setenv("CLYDE_PATH", (src + "/tests/e2e/cases:" + src + "/scripts/thesis").c_str(), 1);
    // The linear blocks and the imported columns, each driving the lag.
    write("drive_g.t", "CONNECTING SYSTEM drive_g\nu[g] = y[src]\nu[src_lag] = y[g]\nEND\n");
    write("drive_import.t", "CONNECTING SYSTEM drive_import\nu[src_lag] = u[src]\nEND\n");
  }
  void TearDown() override {
    unsetenv("CLYDE_PATH");
    SessionTest::TearDown();
  }

  Results run_on(const interp::Model& m, double t1) {
    RunState state;
    RunRequest req;
    req.t1 = t1;
    Simulator sim(m, session().settings());
    return sim.run(state, session().parameters(), session().initial_values(), req, all_);
  }

  std::vector<int> all_;
};

void expect_identical(const Results& a, const Results& b) {
  ASSERT_FALSE(a.failure) << a.failure->message;
  ASSERT_FALSE(b.failure) << b.failure->message;
  EXPECT_GT(a.rows(), 2u);
  EXPECT_EQ(a.time, b.time);  // bit for bit: vector<double> ==
  EXPECT_EQ(a.data, b.data);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.events.size(), b.events.size());
}

TEST_P(Clone, RunsAsTheOriginalAlsoAtTheSameTime) {
  ASSERT_TRUE(run(GetParam().commands)) << err();
  const interp::Model& m = *session().model();
  for (size_t v = 0; v < m.variables().size(); ++v)
    if (m.variables()[v].kind != interp::VarKind::Time) all_.push_back(static_cast<int>(v));
  ASSERT_FALSE(m.blocks().empty());
  const std::shared_ptr<const interp::Model> c = m.clone();
  for (size_t b = 0; b < m.blocks().size(); ++b) {
    const interp::Block& original = *m.blocks()[b].block;
    const interp::Block& copy = *c->blocks()[b].block;
    EXPECT_NE(&copy, &original);
    EXPECT_EQ(typeid(copy), typeid(original));
  }
  const double t1 = GetParam().t1;
  const Results alone = run_on(m, t1);
  Results original, cloned;
  std::thread a([&] { original = run_on(m, t1); });
  std::thread b([&] { cloned = run_on(*c, t1); });
  a.join();
  b.join();
  expect_identical(alone, original);
  expect_identical(alone, cloned);
}

INSTANTIATE_TEST_SUITE_P(EveryBlock, Clone, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace clyde::test
