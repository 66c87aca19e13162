// The CONTINUOUS SYSTEMs dyngen writes, loaded by a session beside the arm
// block on the same table: `motion` simulates as the block does (1e-9 over
// 10 s at tight tolerances), `system`'s outputs M and Q are the block's
// CRBA and RNEA at random states (1e-12 of the largest entry). The chains
// are the first 1..6 joints of tests/blocks/arms/mixed6.dh (two slides,
// friction, dampers, springs, products of inertia, an end mass),
// slide3.dh and three_link.dh. The PUMA 560 table is not among them: the
// arm block refuses its inertias (tests/blocks/dyngen_test.cpp checks its
// M and Q against RNEA directly).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/arm/dh_table.hpp"
#include "blocks/arm/dynamics.hpp"
#include "blocks/registry.hpp"
#include "tests/blocks/support/random_chain.hpp"
#include "tests/blocks/support/stored_columns.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

namespace arm = blocks::arm;

std::string arms_dir() { return std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/"; }

// `file` with only its first `joints` joint lines (all of them for 0).
std::string first_joints(const std::string& file, int joints) {
  std::ifstream in(arms_dir() + file);
  EXPECT_TRUE(in.good()) << file;
  std::ostringstream out;
  std::string line;
  int seen = 0;
  while (std::getline(in, line)) {
    const bool joint = line.rfind("R ", 0) == 0 || line.rfind("P ", 0) == 0;
    if (joint && joints > 0 && ++seen > joints) continue;
    out << line << '\n';
  }
  return out.str();
}

struct Case {
  std::string name;  // a file name stem
  std::string table;
  // No friction: the motion is chaotic, and the arm block against itself
  // from a start 1e-15 apart spreads as far as dyngen against it.
  bool chaotic = false;
};

// Every joint line of `table` with a damper (the undamped arms, damped).
std::string damped(const std::string& table) {
  std::istringstream in(table);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line))
    out << line << (line.rfind("R ", 0) == 0 || line.rfind("P ", 0) == 0 ? " damper=0.5" : "") << '\n';
  return out.str();
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (int n = 1; n <= 6; ++n) out.push_back({"mixed" + std::to_string(n), first_joints("mixed6.dh", n)});
  out.push_back({"slide3", first_joints("slide3.dh", 0), true});
  out.push_back({"three_link", first_joints("three_link.dh", 0), true});
  out.push_back({"slide3_damped", damped(first_joints("slide3.dh", 0))});
  out.push_back({"three_link_damped", damped(first_joints("three_link.dh", 0))});
  return out;
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

class DyngenSystems : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
  }

  // The chain as the arm block reads it from the table written for `c`.
  arm::Chain chain(const Case& c) {
    write(c.name + ".dh", c.table);
    const arm::DhTable t = arm::read_dh_table((dir() / (c.name + ".dh")).string());
    EXPECT_TRUE(t.ok()) << c.name << ": " << (t.errors.empty() ? "" : t.errors.front());
    return t.chain;
  }

  // The largest difference of any position or rate between the generated
  // system `generated` and the arm block on c's table over 10 s, both from
  // `st`, no torques, dopri45 at 1e-12 and 1e-14.
  double against_arm(const Case& c, const std::string& generated, int n, const arm::test::RandomState& st) {
    std::string commands = "syst " + generated + " arm(" + c.name + ".dh)\nstore";
    std::vector<std::string> mine, block;
    for (int i = 1; i <= n; ++i) {
      const std::string k = std::to_string(i);
      mine.insert(mine.end(), {"theta" + k, "thetadot" + k});
      block.insert(block.end(), {"q" + k + "[arm]", "qd" + k + "[arm]"});
      commands += " theta" + k + " thetadot" + k + " q" + k + "[arm] qd" + k + "[arm]";
    }
    commands += "\n";
    for (int i = 0; i < n; ++i) {
      const std::string k = std::to_string(i + 1);
      commands += "init theta" + k + ": " + num(st.q[i]) + "\ninit q" + k + "[arm]: " + num(st.q[i]) +
                  "\ninit thetadot" + k + ": " + num(st.qd[i]) + "\ninit qd" + k + "[arm]: " +
                  num(st.qd[i]) + "\n";
    }
    commands += "algor dopri45\nerror 1e-12 1e-14\nsimu 0 10 0.01\n";
    EXPECT_TRUE(run(commands)) << c.name << ": " << err();
    EXPECT_EQ(results().rows(), 1001u);
    return largest_difference(results(), mine, block);
  }
};

TEST_F(DyngenSystems, MotionSystemsSimulateAsTheArmBlockUpToSixLinks) {
  std::mt19937_64 rng(1012);
  for (const Case& c : cases()) {
    const arm::Chain ch = chain(c);
    const int n = ch.joints();
    ASSERT_TRUE(run("dyngen " + c.name + ".dh motion gen_" + c.name + ".t")) << err();
    // Both start from the same random state, no torques, for 10 s.
    const arm::test::RandomState st = arm::test::random_state(ch, rng);
    const double worst = against_arm(c, "gen_" + c.name, n, st);
    std::printf("  %-17s %d joints: motion system vs arm, largest difference over 10 s %.3g\n",
                c.name.c_str(), n, worst);
    if (!c.chaotic) {
      EXPECT_LT(worst, 1e-9) << c.name;
      continue;
    }
    // The same run of the block beside a twin started 1e-15 away in every
    // joint (joint 1 alone would not do: about the vertical, it is cyclic).
    std::string twin = "syst arm(" + c.name + ".dh) twin=arm(" + c.name + ".dh)\nstore";
    std::vector<std::string> a, b;
    for (int i = 1; i <= n; ++i) {
      const std::string k = std::to_string(i);
      a.insert(a.end(), {"q" + k + "[arm]", "qd" + k + "[arm]"});
      b.insert(b.end(), {"q" + k + "[twin]", "qd" + k + "[twin]"});
      twin += " q" + k + "[arm] qd" + k + "[arm] q" + k + "[twin] qd" + k + "[twin]";
    }
    twin += "\n";
    for (int i = 0; i < n; ++i) {
      const std::string k = std::to_string(i + 1);
      const double q = st.q[i] + 1e-15;
      twin += "init q" + k + "[arm]: " + num(st.q[i]) + "\ninit q" + k + "[twin]: " + num(q) +
              "\ninit qd" + k + "[arm]: " + num(st.qd[i]) + "\ninit qd" + k + "[twin]: " + num(st.qd[i]) + "\n";
    }
    ASSERT_TRUE(run(twin + "algor dopri45\nerror 1e-12 1e-14\nsimu 0 10 0.01\n")) << c.name << ": " << err();
    const double spread = largest_difference(results(), a, b);
    std::printf("  %-17s %d joints: arm vs arm started 1e-15 apart: %.3g\n", c.name.c_str(), n, spread);
    EXPECT_GT(spread, 1e-9) << c.name << " is not chaotic";
    EXPECT_LT(worst, 10 * spread) << c.name;
  }
}

TEST_F(DyngenSystems, SymbolicInverseMotionSystemsSimulateAsTheArmBlockUpToFourLinks) {
  // `motion FILE.t inverse`: q'' = adj(M)/det(M) (tau - Q), Cramer's rule
  // written once; the same motion as the arm block (and so as cholesky).
  std::mt19937_64 rng(2024);
  for (const Case& c : cases()) {
    const arm::Chain ch = chain(c);
    const int n = ch.joints();
    if (c.chaotic || n > 4) continue;
    ASSERT_TRUE(run("dyngen " + c.name + ".dh motion inv_" + c.name + ".t inverse")) << err();
    const arm::test::RandomState st = arm::test::random_state(ch, rng);
    const double worst = against_arm(c, "inv_" + c.name, n, st);
    std::printf("  %-17s %d joints: inverse motion system vs arm, largest difference over 10 s %.3g\n",
                c.name.c_str(), n, worst);
    EXPECT_LT(worst, 1e-9) << c.name;
  }
}

TEST_F(DyngenSystems, SymbolicInverseIsCramersRuleAndRefusedBeyondFourLinks) {
  write("two.dh", first_joints("mixed6.dh", 2));
  ASSERT_TRUE(run("dyngen two.dh motion inv2.t inverse")) << err();
  std::ifstream in(dir() / "inv2.t");
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  EXPECT_NE(t.find("detM = M11*M22-M21^2\n"), std::string::npos) << t;
  EXPECT_NE(t.find("MM11 = (M22)/detM\n"), std::string::npos) << t;
  EXPECT_NE(t.find("MM21 = (-M21)/detM\n"), std::string::npos) << t;
  EXPECT_NE(t.find("dthetadot2 = MM21*(tau1-Q1) + MM22*(tau2-Q2)\n"), std::string::npos) << t;
  write("five.dh", first_joints("mixed6.dh", 5));
  EXPECT_FALSE(run("dyngen five.dh motion inv5.t inverse"));
  EXPECT_NE(err().find(":1:30: error: a symbolic inverse of M is written for up to 4 coordinates"), std::string::npos)
      << err();
}

TEST_F(DyngenSystems, SystemOutputsAreCrbaAndRneaAtRandomStates) {
  std::mt19937_64 rng(2012);
  for (const Case& c : cases()) {
    const arm::Chain ch = chain(c);
    const int n = ch.joints();
    ASSERT_TRUE(run("dyngen " + c.name + ".dh system mq_" + c.name + ".t")) << err();
    arm::Workspace ws(ch);
    std::string store = "store";
    for (int i = 1; i <= n; ++i) {
      for (int j = 1; j <= n; ++j) store += " M" + std::to_string(i) + std::to_string(j);
      store += " Q" + std::to_string(i);
    }
    for (int trial = 0; trial < 5; ++trial) {
      const arm::test::RandomState st = arm::test::random_state(ch, rng);
      std::string commands = "syst mq_" + c.name + "\n" + store + "\n";
      for (int i = 0; i < n; ++i) {
        const std::string k = std::to_string(i + 1);
        commands += "par theta" + k + ": " + num(st.q[i]) + "\npar thetadot" + k + ": " + num(st.qd[i]) + "\n";
      }
      ASSERT_TRUE(run(commands + "simu 0 1e-6 1e-6\n")) << c.name << ": " << err();
      Eigen::MatrixXd m(n, n);
      Eigen::VectorXd q(n);
      arm::mass_matrix(ch, ws, st.q, m);
      arm::bias(ch, ws, st.q, st.qd, q);
      const double scale_m = m.cwiseAbs().maxCoeff(), scale_q = std::max(1.0, q.cwiseAbs().maxCoeff());
      const interp::Results& r = results();
      auto first = [&](const std::string& name) {
        const int col = r.column_of(name);
        EXPECT_GE(col, 0) << name;
        return col < 0 ? NAN : r.at(0, static_cast<std::size_t>(col));
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j)
          EXPECT_NEAR(first("M" + std::to_string(i + 1) + std::to_string(j + 1)), m(i, j), 1e-12 * scale_m)
              << c.name << " M(" << i + 1 << "," << j + 1 << ")";
        EXPECT_NEAR(first("Q" + std::to_string(i + 1)), q[i], 1e-12 * scale_q) << c.name << " Q(" << i + 1 << ")";
      }
    }
  }
}

// scripts/thesis/three_link_sym.dh's `motion` system alone against the
// three hand-repaired listings (ThreeLinkSys, MQValue, ConnectingSys) in
// three chapter 3 figures, at the figures' settings (thesis_arm.t);
// tests/bench/dyngen_three_link.sh counts the instructions of both.
TEST_F(DyngenSystems, ThreeLinkGenRunsTheChapter3FiguresAsTheListings) {
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  ASSERT_TRUE(run("dyngen " CLYDE_SOURCE_DIR "/scripts/thesis/three_link_sym.dh motion ThreeLinkGen.t"))
      << err();
  const std::vector<std::string> names = {"theta1", "theta2", "theta3", "thetadot1", "thetadot2", "thetadot3"};
  struct Figure {
    const char* name;
    const char* listings;  // settings for the listings
    const char* generated;
  };
  const Figure figures[] = {
      {"Fig 3.5", "", ""},
      {"Fig 3.6", "init theta2: -1.55\n", "init theta2: -1.55\n"},
      {"Fig 3.11", "par torque1: 0.1\npar torque2: 5.88\npar torque3: 0.98\n",
       "par tau1: 0.1\npar tau2: 5.88\npar tau3: 0.98\n"},
  };
  const std::string tail = "\nsimu 0 10 0.01\n";
  for (const Figure& f : figures) {
    ASSERT_TRUE(run(std::string("thesis_arm 0.5\n") + f.listings + tail)) << f.name << err();
    std::vector<std::vector<double>> listing;
    for (const std::string& n : names) {
      const int c = results().column_of(n);
      ASSERT_GE(c, 0) << n;
      std::vector<double> col;
      for (std::size_t i = 0; i < results().rows(); ++i) col.push_back(results().at(i, static_cast<std::size_t>(c)));
      listing.push_back(col);
    }
    ASSERT_TRUE(run(std::string("syst ThreeLinkGen\nstore theta1 theta2 theta3 thetadot1 thetadot2 thetadot3\n"
                                "algor dopri45\nerror 1e-12 1e-14\n") + f.generated + tail))
        << f.name << err();
    ASSERT_EQ(results().rows(), 1001u);
    double worst = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const int c = results().column_of(names[k]);
      for (std::size_t i = 0; i < results().rows(); ++i)
        worst = std::max(worst, std::abs(results().at(i, static_cast<std::size_t>(c)) - listing[k][i]));
    }
    std::printf("  %-8s ThreeLinkGen vs the listings: largest difference %.3g (rad, rad/s)\n", f.name, worst);
    EXPECT_LT(worst, 1e-9) << f.name;
  }
  unsetenv("CLYDE_PATH");
}

}  // namespace
}  // namespace clyde::test
