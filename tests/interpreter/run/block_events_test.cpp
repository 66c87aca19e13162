// Native blocks' events against exact answers: a sampled zero-order hold
// driving a parsed integrator (the sum of the held values times the
// period), a switching function located at a known time with on_event
// changing a mode and resetting a state, `init` of a discrete variable,
// `simu cont` keeping the next sample instant, and on_event that never
// settles (an error, the results kept).
#include <cmath>
#include <memory>

#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::BlockEvent;
using interp::BlockValues;

// Holds its input u, sampled every h, in the discrete output `held`.
class Hold final : public interp::Cloneable<Hold> {
 public:
  Hold() {
    h_ = declare_parameter({.name = "h", .unit = "s", .value = 0.1, .above = 0, .doc = "period"});
    stall_ = declare_parameter({.name = "stall", .value = 0, .min = 0, .max = 1, .integer = true,
                                .doc = "1: the next sample is due now (an error)"});
    u_ = declare_input({.name = "u", .value = 0, .doc = "sampled input"});
    held_ = declare_discrete({.name = "held", .doc = "u at the last sample"});
    samples_ = declare_auxiliary({.name = "samples", .doc = "samples taken",
                                  .depends_on = interp::no_inputs()});
    declare_unit({samples_});
  }
  bool sampled() const override { return true; }
  double sample(double t, BlockValues& v) override {
    v.set(held_, v.get(u_));
    ++count_;
    return v.get(stall_) != 0 ? t : t + v.get(h_);
  }
  void evaluate(int, BlockValues& v) override { v.set(samples_, count_); }
  std::string on_start(BlockValues&) override {
    count_ = 0;
    return "";
  }

 private:
  int h_, stall_, u_, held_, samples_;
  long count_ = 0;
};

// x' = -x in mode 1 until x = 1/2 (t = ln 2), where on_event resets x to 0
// and sets mode 0: x' = 1 until x = 1/2 again (t = ln 2 + 1/2), then mode
// 2: x' = 0.
class Flip final : public interp::Cloneable<Flip> {
 public:
  Flip() {
    x_ = declare_state({.name = "x", .value = 1, .doc = "the state", .derivative = "dx"});
    mode_ = declare_discrete({.name = "mode", .value = 1, .doc = "1 decay, 0 rise, 2 hold"});
    s_ = declare_switch({.name = "s", .doc = "x - 1/2"});
    declare_unit({derivative_of(x_), s_});
  }
  void evaluate(int, BlockValues& v) override {
    const double m = v.get(mode_), x = v.get(x_);
    v.set(derivative_of(x_), m == 1 ? -x : m == 0 ? 1 : 0);
    // Done with the switch in mode 2: a constant away from zero, so that
    // x resting at 1/2 crosses nothing.
    v.set(s_, m == 2 ? 1 : x - 0.5);
  }
  bool on_event(const BlockEvent& e, BlockValues& v) override {
    for (const auto& [var, dir] : e.crossed) {
      if (var != s_) continue;
      if (dir < 0 && v.get(mode_) == 1) {
        v.set(mode_, 0);
        v.set(x_, 0);
        return true;
      }
      if (dir > 0 && v.get(mode_) == 0) {
        v.set(mode_, 2);
        return true;
      }
    }
    return false;
  }

 private:
  int x_, mode_, s_;
};

// Toggles its mode at every event once t has passed 1/2: never settles.
class Restless final : public interp::Cloneable<Restless> {
 public:
  Restless() {
    t_ = declare_time();
    x_ = declare_state({.name = "x", .value = 0, .doc = "a clock", .derivative = "dx"});
    mode_ = declare_discrete({.name = "mode", .doc = "toggled"});
    s_ = declare_switch({.name = "late", .doc = "t - 1/2"});
    declare_unit({derivative_of(x_), s_});
  }
  void evaluate(int, BlockValues& v) override {
    v.set(derivative_of(x_), 1);
    v.set(s_, v.get(t_) - 0.5);
  }
  bool on_event(const BlockEvent& e, BlockValues& v) override {
    if (e.t < 0.5) return false;
    v.set(mode_, 1 - v.get(mode_));
    return true;
  }

 private:
  int t_, x_, mode_, s_;
};

constexpr const char* kIntegrator = R"(CONTINUOUS SYSTEM integ
INPUT v
TIME t
STATE x
DER dx
dx = v
END
)";

class BlockEvents : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    interp::register_block({"testhold", "zero-order hold",
                            [](const std::vector<std::string>&, std::string&) {
                              return std::make_unique<Hold>();
                            }});
    interp::register_block({"testflip", "a mode switched at x = 1/2",
                            [](const std::vector<std::string>&, std::string&) {
                              return std::make_unique<Flip>();
                            }});
    interp::register_block({"testrestless", "never settles",
                            [](const std::vector<std::string>&, std::string&) {
                              return std::make_unique<Restless>();
                            }});
    write("integ.t", kIntegrator);
    write("wire.t", "CONNECTING SYSTEM wire\nu[testhold] = sin(t[integ])\nv[integ] = held[testhold]\nEND\n");
  }

  // The exact integral of the held sin(t) from 0 to t_end (a multiple of h).
  static double held_integral(double h, int n) {
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += std::sin(k * h);
    return sum * h;
  }
};

TEST_F(BlockEvents, AZeroOrderHoldDrivesAParsedIntegrator) {
  ASSERT_TRUE(run("syst testhold integ wire\nstore x held samples\nsimu 0 1 0.05")) << err();
  EXPECT_NEAR(final_value("x"), held_integral(0.1, 10), 1e-12);
  // Samples at 0, 0.1, ..., 1.0: eleven, the last at the end.
  EXPECT_EQ(final_value("samples"), 11);
  EXPECT_NEAR(final_value("held"), std::sin(1.0), 1e-15);
  // Between samples the held value is constant: at t = 0.15 it is sin(0.1).
  const interp::Results& r = results();
  const size_t held = static_cast<size_t>(r.column_of("held"));
  for (size_t row = 0; row < r.rows(); ++row)
    if (std::abs(r.time[row] - 0.15) < 1e-12) {
      EXPECT_EQ(r.at(row, held), std::sin(0.1));
    }
}

TEST_F(BlockEvents, ABlockSamplesAfterTheSampledBlockItReads) {
  // b holds what a holds, both every 0.1 s; loaded first, b still samples
  // after a at each instant, so it holds sin(t_k) too, without a period's delay.
  write("chain.t", "CONNECTING SYSTEM chain\nu[a] = sin(t[integ])\nu[b] = held[a]\n"
                   "v[integ] = held[b]\nEND\n");
  ASSERT_TRUE(run("syst b=testhold a=testhold integ chain\nstore x\nsimu 0 1 0.05")) << err();
  EXPECT_NEAR(final_value("x"), held_integral(0.1, 10), 1e-12);
  const interp::Model& m = *session().model();
  ASSERT_EQ(m.sampled_blocks().size(), 2u);
  EXPECT_EQ(m.systems()[m.blocks()[m.sampled_blocks()[0]].system]->name, "a");
}

TEST_F(BlockEvents, ContinuingKeepsTheNextSampleInstant) {
  // Stopping between samples (0.55) and going on must give the same answer.
  ASSERT_TRUE(run("syst testhold integ wire\nstore x samples\nsimu 0 0.55 0.05\nsimu cont 1")) << err();
  EXPECT_NEAR(final_value("x"), held_integral(0.1, 10), 1e-12);
  // The block starts again at a resume (on_start counts from 0): samples at
  // 0.6, ..., 1.0, not at 0.55.
  EXPECT_EQ(final_value("samples"), 5);
}

TEST_F(BlockEvents, ASampleTimeThatDoesNotAdvanceIsAnError) {
  ASSERT_TRUE(run("syst testhold integ wire\npar stall: 1"));
  EXPECT_FALSE(run("simu 0 1"));
  EXPECT_NE(err().find("the sampling time of block testhold did not advance"), std::string::npos)
      << err();
}

TEST_F(BlockEvents, ASwitchingFunctionIsLocatedAndOnEventResets) {
  ASSERT_TRUE(run("syst testflip\nstore x mode s\nerror 1e-12\nsimu 0 2 0.1")) << err();
  std::vector<double> falling, rising, mode_changes;
  for (const interp::EventRecord& e : results().events) {
    if (e.what == "s crossed zero falling") falling.push_back(e.time);
    if (e.what == "s crossed zero rising") rising.push_back(e.time);
    if (e.what.rfind("mode from", 0) == 0) mode_changes.push_back(e.time);
  }
  ASSERT_EQ(falling.size(), 1u);
  ASSERT_EQ(rising.size(), 1u);
  EXPECT_NEAR(falling[0], std::log(2.0), 1e-10);
  EXPECT_NEAR(rising[0], std::log(2.0) + 0.5, 1e-10);
  ASSERT_EQ(mode_changes.size(), 2u);
  EXPECT_EQ(final_value("mode"), 2);
  EXPECT_NEAR(final_value("x"), 0.5, 1e-10);
  ASSERT_TRUE(run("disp events")) << err();
  EXPECT_NE(out().find("mode from 1 to 0"), std::string::npos) << out();
}

TEST_F(BlockEvents, InitSetsADiscreteVariable) {
  // Mode 0 from the start: x' = 1 from x = 1, never back to 1/2.
  ASSERT_TRUE(run("syst testflip\ninit mode: 0\nstore x mode\nsimu 0 1 0.1")) << err();
  EXPECT_NEAR(final_value("x"), 2, 1e-9);
  EXPECT_EQ(final_value("mode"), 0);
  ASSERT_TRUE(run("init mode")) << err();
  EXPECT_NE(out().find("mode: 0"), std::string::npos) << out();
}

TEST_F(BlockEvents, OnEventThatNeverSettlesIsAnErrorWithTheResultsKept) {
  EXPECT_FALSE(run("syst testrestless\nstore x\nsimu 0 1 0.1"));
  EXPECT_NE(err().find("the events did not settle: block testrestless"), std::string::npos) << err();
  const interp::Results& r = results();
  ASSERT_GE(r.rows(), 5u);
  EXPECT_NEAR(r.time.back(), 0.5, 1e-9);
  EXPECT_NEAR(final_value("x"), 0.5, 1e-9);
}

}  // namespace
}  // namespace clyde::test
