// The native blocks in dyngen's C++ output (dyngen FILE cpp FILE.cpp,
// compiled at build time by tests/CMakeLists.txt), registered here and run
// in a session: three_link (tests/blocks/arms/three_link.dh, no symbols)
// against the arm block on the same table, and three_link_sym
// (scripts/thesis/three_link_sym.dh, every entry a parameter) against
// dyngen's `motion` system of that table with parameters changed in both.
// Both runs are damped (0.5 N m s/rad at every joint, through the tau
// inputs for the generated ones): undamped, the three-link arm is chaotic
// and two right models part beyond 1e-9 (tests/blocks/dyngen_systems_test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/system/block.hpp"
#include "tests/blocks/support/stored_columns.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde_dyngen {
void register_three_link_block();
void register_three_link_sym_block();
}  // namespace clyde_dyngen

namespace clyde::test {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class DyngenBlock : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    clyde_dyngen::register_three_link_block();
    clyde_dyngen::register_three_link_sym_block();
  }

};

TEST_F(DyngenBlock, DeclaresItselfConsistently) {
  const interp::BlockType* t = interp::find_block_type("three_link");
  ASSERT_NE(t, nullptr);
  std::string error;
  const auto block = t->make({}, error);
  ASSERT_NE(block, nullptr) << error;
  EXPECT_TRUE(interp::declaration_problems(*block).empty());
  for (const char* name : {"q1", "qd3", "tau2", "dqd1"}) EXPECT_GE(block->find(name), 0) << name;
  EXPECT_EQ(t->make({"x"}, error), nullptr);
  EXPECT_NE(error.find("takes no arguments"), std::string::npos) << error;
  const interp::BlockType* sym = interp::find_block_type("three_link_sym");
  ASSERT_NE(sym, nullptr);
  const auto sym_block = sym->make({}, error);
  ASSERT_NE(sym_block, nullptr) << error;
  EXPECT_TRUE(interp::declaration_problems(*sym_block).empty());
  for (const char* name : {"l1", "m3", "I2Z", "G"}) {
    const int v = sym_block->find(name);
    ASSERT_GE(v, 0) << name;
    EXPECT_EQ(sym_block->variables()[static_cast<std::size_t>(v)].kind, interp::BlockVarKind::Parameter) << name;
    EXPECT_GT(sym_block->variables()[static_cast<std::size_t>(v)].value, 0) << name;
  }
}

TEST_F(DyngenBlock, ThreeLinkSimulatesAsTheArmBlock) {
  // The table with a damper at every joint, for the arm block.
  std::istringstream in(file_text(CLYDE_SOURCE_DIR "/tests/blocks/arms/three_link.dh"));
  std::ostringstream table;
  for (std::string line; std::getline(in, line);)
    table << line << (line.rfind("R ", 0) == 0 ? " damper=0.5" : "") << '\n';
  write("three_link_damped.dh", table.str());
  write("damp.t",
        "CONNECTING SYSTEM damp\ntau1[three_link] = -0.5*qd1[three_link]\n"
        "tau2[three_link] = -0.5*qd2[three_link]\ntau3[three_link] = -0.5*qd3[three_link]\nEND\n");
  std::string commands = "syst three_link arm(three_link_damped.dh) damp\nstore";
  std::vector<std::string> mine, block;
  const double q0[] = {0.3, -1.1, 0.7}, qd0[] = {1.5, -0.4, 2.0};
  std::string inits;
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    mine.insert(mine.end(), {"q" + k + "[three_link]", "qd" + k + "[three_link]"});
    block.insert(block.end(), {"q" + k + "[arm]", "qd" + k + "[arm]"});
    commands += " q" + k + "[three_link] qd" + k + "[three_link] q" + k + "[arm] qd" + k + "[arm]";
    for (const char* who : {"three_link", "arm"})
      inits += "init q" + k + "[" + who + "]: " + std::to_string(q0[i - 1]) + "\ninit qd" + k + "[" + who +
               "]: " + std::to_string(qd0[i - 1]) + "\n";
  }
  ASSERT_TRUE(run(commands + "\n" + inits + "algor dopri45\nerror 1e-12 1e-14\nsimu 0 10 0.01\n")) << err();
  ASSERT_EQ(results().rows(), 1001u);
  const double worst = largest_difference(results(), mine, block);
  std::printf("  three_link native block vs arm, damped, largest difference over 10 s %.3g\n", worst);
  EXPECT_LT(worst, 1e-9);
  // Not a test that cannot fail: the motion is far from rest at the end.
  EXPECT_GT(std::abs(final_value("qd1[arm]")) + std::abs(final_value("q2[arm]") - q0[1]), 1e-3);
}

TEST_F(DyngenBlock, ThreeLinkSymParametersActAsTheMotionSystems) {
  ASSERT_TRUE(run("dyngen " CLYDE_SOURCE_DIR "/scripts/thesis/three_link_sym.dh motion gen.t")) << err();
  write("damp.t",
        "CONNECTING SYSTEM damp\n"
        "tau1[three_link_sym] = -0.5*qd1[three_link_sym]\ntau2[three_link_sym] = -0.5*qd2[three_link_sym]\n"
        "tau3[three_link_sym] = -0.5*qd3[three_link_sym]\n"
        "tau1[gen] = -0.5*thetadot1[gen]\ntau2[gen] = -0.5*thetadot2[gen]\ntau3[gen] = -0.5*thetadot3[gen]\nEND\n");
  std::string commands = "syst three_link_sym gen damp\nstore";
  std::vector<std::string> mine, motion;
  std::string inits;
  const double q0[] = {0.2, -0.9, 1.2}, qd0[] = {-1.0, 0.8, 1.7};
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    // q1 alone would be ambiguous (gen's Q1: names are not case-sensitive).
    const std::string q = "q" + k + "[three_link_sym]", qd = "qd" + k + "[three_link_sym]";
    mine.insert(mine.end(), {q, qd});
    motion.insert(motion.end(), {"theta" + k, "thetadot" + k});
    commands += " " + q + " " + qd + " theta" + k + " thetadot" + k;
    inits += "init " + q + ": " + std::to_string(q0[i - 1]) + "\ninit theta" + k + ": " +
             std::to_string(q0[i - 1]) + "\ninit " + qd + ": " + std::to_string(qd0[i - 1]) +
             "\ninit thetadot" + k + ": " + std::to_string(qd0[i - 1]) + "\n";
  }
  // Parameters away from the table's values, the same in both.
  std::string pars;
  for (const char* who : {"three_link_sym", "gen"})
    pars += std::string("par m3[") + who + "]: 0.9\npar l2[" + who + "]: 0.6\npar I2Z[" + who + "]: 0.03\n";
  ASSERT_TRUE(run(commands + "\n" + inits + pars + "algor dopri45\nerror 1e-12 1e-14\nsimu 0 10 0.01\n"))
      << err();
  ASSERT_EQ(results().rows(), 1001u);
  const double worst = largest_difference(results(), mine, motion);
  std::printf("  three_link_sym native block vs motion system, damped, changed parameters, over 10 s %.3g\n",
              worst);
  EXPECT_LT(worst, 1e-9);
}

// Without mass or inertia M is 0, not positive definite: the block gives no
// accelerations (NaN), and the run fails saying so, its first point kept.
TEST_F(DyngenBlock, AMassMatrixThatIsNotPositiveDefiniteFailsTheRun) {
  std::string zero;
  for (const char* n : {"m1", "m2", "m3", "I1X", "I1Y", "I1Z", "I2X", "I2Y", "I2Z", "I3X", "I3Y", "I3Z"})
    zero += std::string("par ") + n + ": 0\n";
  EXPECT_FALSE(run("syst three_link_sym\n" + zero + "simu 0 1 0.1"));
  EXPECT_NE(err().find("finite"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
