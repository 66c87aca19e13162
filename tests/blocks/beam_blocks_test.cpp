// beam_exact and beam_modal as blocks: well declared, their analytic
// answers wired to the right variables, their right-hand sides the
// state-space they announce, and their arguments and parameters checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "blocks/beam/beam_exact_block.hpp"
#include "blocks/beam/beam_modal_block.hpp"

namespace clyde::blocks::beam {
namespace {

using interp::BlockVarKind;

// A block over its own slots (slot i holds variable i).
struct Bench {
  std::unique_ptr<interp::Block> block;
  std::vector<double> slots;
  std::vector<uint32_t> slot_of;
  interp::BlockValues values{nullptr, nullptr};

  explicit Bench(std::unique_ptr<interp::Block> b) : block(std::move(b)) {
    const auto& vars = block->variables();
    slots.assign(vars.size(), 0);
    for (size_t i = 0; i < vars.size(); ++i)
      if (vars[i].kind == BlockVarKind::Parameter || vars[i].kind == BlockVarKind::Input)
        slots[i] = vars[i].value;
    slot_of.resize(vars.size());
    std::iota(slot_of.begin(), slot_of.end(), 0u);
    values = interp::BlockValues(slots.data(), slot_of.data());
  }
  double& at(const std::string& name) {
    const int v = block->find(name);
    EXPECT_GE(v, 0) << name;
    return slots[static_cast<size_t>(v)];
  }
  void evaluate_all() {
    for (size_t u = 0; u < block->units().size(); ++u) block->evaluate(static_cast<int>(u), values);
  }
};

std::unique_ptr<interp::Block> make(bool exact, std::vector<std::string> args) {
  std::string error;
  auto b = exact ? BeamExactBlock::make(args, error) : BeamModalBlock::make(args, error);
  EXPECT_TRUE(b) << error;
  return b;
}

TEST(BeamBlocks, AreDeclaredConsistently) {
  for (bool exact : {true, false})
    for (const char* n : {"1", "8", "200"}) {
      const auto b = make(exact, {n});
      EXPECT_TRUE(interp::declaration_problems(*b).empty());
      int states = 0;
      for (const auto& v : b->variables()) states += v.kind == BlockVarKind::State;
      EXPECT_EQ(states, 2 * (std::stoi(n) + 1));
    }
}

TEST(BeamBlocks, RefuseBadArguments) {
  for (bool exact : {true, false})
    for (std::vector<std::string> args : {std::vector<std::string>{"0"}, {"201"}, {"2.5"}, {"x"}, {"2", "3"}}) {
      std::string error;
      auto b = exact ? BeamExactBlock::make(args, error) : BeamModalBlock::make(args, error);
      EXPECT_FALSE(b);
      EXPECT_FALSE(error.empty());
    }
}

TEST(BeamBlocks, TheExactBlocksAnalyticAnswerNamesItsVariables) {
  Bench b(make(true, {"4"}));
  ASSERT_EQ(b.block->start(b.values), "");
  const interp::AnalyticResponse* a = b.block->analytic();
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->inputs(), std::vector<int>{b.block->find("tau")});
  ASSERT_EQ(a->outputs(), (std::vector<int>{b.block->find("theta"), b.block->find("ytip"),
                                            b.block->find("thetatip")}));
  EXPECT_EQ(a->modal_realisation(4).A.rows(), 10);
  EXPECT_EQ(a->poles(3).size(), 3u);
  EXPECT_NE(a->realisation_description(4).find("4 modes"), std::string::npos);
}

TEST(BeamBlocks, TheRightHandSideIsTheAnnouncedStateSpace) {
  Bench b(make(true, {"3"}));
  b.at("I0") = 0.1;
  b.at("m") = 0.05;
  ASSERT_EQ(b.block->start(b.values), "");
  const interp::StateSpace ss = b.block->analytic()->modal_realisation(3);
  const auto& vars = b.block->variables();
  std::vector<int> states;
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].kind == BlockVarKind::State) states.push_back(static_cast<int>(i));
  Eigen::VectorXd x(static_cast<Eigen::Index>(states.size()));
  for (size_t i = 0; i < states.size(); ++i) {
    x(static_cast<Eigen::Index>(i)) = 0.1 * std::sin(1.0 + static_cast<double>(i));
    b.slots[static_cast<size_t>(states[i])] = x(static_cast<Eigen::Index>(i));
  }
  b.at("tau") = 0.7;
  b.evaluate_all();
  const Eigen::VectorXd dx = ss.A * x + ss.B.col(0) * 0.7;
  const Eigen::VectorXd y = ss.C * x;
  for (size_t i = 0; i < states.size(); ++i)
    EXPECT_DOUBLE_EQ(b.slots[static_cast<size_t>(vars[static_cast<size_t>(states[i])].paired)],
                     dx(static_cast<Eigen::Index>(i)));
  EXPECT_DOUBLE_EQ(b.at("theta"), y(0));
  EXPECT_DOUBLE_EQ(b.at("ytip"), y(1));
  EXPECT_DOUBLE_EQ(b.at("thetatip"), y(2));
}

TEST(BeamBlocks, TheModalBlockAccelerates) {
  // At rest, a torque accelerates the hub at the rate of the mass matrix's inverse.
  Bench b(make(false, {"2"}));
  ASSERT_EQ(b.block->start(b.values), "");
  b.at("tau") = 1;
  b.evaluate_all();
  EXPECT_GT(b.slots[static_cast<size_t>(b.block->variables()[static_cast<size_t>(b.block->find("thetad"))].paired)], 3);
  EXPECT_EQ(b.at("theta"), 0);
}

TEST(BeamBlocks, RefuseAForceBeyondTheTip) {
  for (bool exact : {true, false}) {
    Bench b(make(exact, {}));
    b.at("a") = 1.5;
    EXPECT_NE(b.block->start(b.values).find("must be <= L = 1, not 1.5"), std::string::npos);
    b.at("a") = 1;
    EXPECT_EQ(b.block->start(b.values), "");
  }
}

}  // namespace
}  // namespace clyde::blocks::beam
