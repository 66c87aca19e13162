// The arm block's units: with `mq`, M and Q are a unit of their own (so the
// model leaves them out of the right-hand side), computed exactly as
// mass_matrix and bias compute them; the dynamics unit writes no auxiliary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm_block.hpp"

namespace clyde::blocks {
namespace {

using interp::BlockVarKind;

// A block over its own slots (slot i holds variable i), NaN until set.
struct Bench {
  std::unique_ptr<ArmBlock> block;
  std::vector<double> slots;
  std::vector<uint32_t> slot_of;
  interp::BlockValues values{nullptr, nullptr};

  explicit Bench(std::vector<std::string> args) {
    std::string error;
    std::unique_ptr<interp::Block> b = ArmBlock::make(args, error);
    EXPECT_TRUE(b) << error;
    block.reset(static_cast<ArmBlock*>(b.release()));
    const auto& vars = block->variables();
    slots.assign(vars.size(), std::nan(""));
    for (size_t i = 0; i < vars.size(); ++i)
      if (vars[i].kind == BlockVarKind::Parameter || vars[i].kind == BlockVarKind::Input)
        slots[i] = vars[i].value;
    slot_of.resize(vars.size());
    std::iota(slot_of.begin(), slot_of.end(), 0u);
    values = interp::BlockValues(slots.data(), slot_of.data());
    EXPECT_EQ(block->start(values), "");
  }
  double& at(const std::string& name) {
    const int v = block->find(name);
    EXPECT_GE(v, 0) << name;
    return slots[static_cast<size_t>(v)];
  }
};

TEST(ArmBlock, MAndQAreAUnitOfTheirOwn) {
  Bench b({"mq"});
  const auto& vars = b.block->variables();
  ASSERT_EQ(b.block->units().size(), 3u) << "end point, dynamics, M and Q";
  int mq_unit = -1;
  for (size_t u = 0; u < b.block->units().size(); ++u) {
    const interp::BlockUnit& unit = b.block->units()[u];
    int auxiliaries = 0;
    for (int w : unit.writes) auxiliaries += vars[static_cast<size_t>(w)].kind == BlockVarKind::Auxiliary;
    if (auxiliaries == 0) continue;
    EXPECT_EQ(auxiliaries, static_cast<int>(unit.writes.size())) << "unit " << u << " mixes";
    EXPECT_EQ(mq_unit, -1) << "one unit writes the auxiliaries";
    mq_unit = static_cast<int>(u);
  }
  ASSERT_GE(mq_unit, 0);
  EXPECT_EQ(b.block->units()[static_cast<size_t>(mq_unit)].writes.size(), 3u * 3u + 3u);
  EXPECT_TRUE(interp::declaration_problems(*b.block).empty());

  // Without mq there is no such unit.
  Bench plain({});
  EXPECT_EQ(plain.block->units().size(), 2u);
}

TEST(ArmBlock, TheMqUnitComputesExactlyMassMatrixAndBias) {
  Bench b({"mq"});
  const double q[3] = {0.3, -0.7, 0.4}, qd[3] = {0.1, -0.2, 0.5};
  for (int i = 0; i < 3; ++i) {
    b.at("q" + std::to_string(i + 1)) = q[i];
    b.at("qd" + std::to_string(i + 1)) = qd[i];
    b.at("tau" + std::to_string(i + 1)) = 0.5 * (i + 1);
  }
  // The dynamics unit leaves M and Q alone.
  for (size_t u = 0; u < b.block->units().size(); ++u) {
    bool aux = false;
    for (int w : b.block->units()[u].writes)
      aux = aux || b.block->variables()[static_cast<size_t>(w)].kind == BlockVarKind::Auxiliary;
    if (!aux) b.block->evaluate(static_cast<int>(u), b.values);
  }
  EXPECT_TRUE(std::isnan(b.at("M_1_1")) && std::isnan(b.at("Q_3")));
  EXPECT_TRUE(std::isfinite(b.at("qdd1")));
  for (size_t u = 0; u < b.block->units().size(); ++u) b.block->evaluate(static_cast<int>(u), b.values);

  arm::Workspace ws(b.block->chain());
  const Eigen::Vector3d qv(q[0], q[1], q[2]), qdv(qd[0], qd[1], qd[2]);
  Eigen::MatrixXd m(3, 3);
  Eigen::VectorXd bias(3);
  arm::mass_matrix(b.block->chain(), ws, qv, m);
  arm::bias(b.block->chain(), ws, qv, qdv, bias);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(b.at("M_" + std::to_string(i + 1) + "_" + std::to_string(j + 1)), m(i, j));
    EXPECT_EQ(b.at("Q_" + std::to_string(i + 1)), bias(i));
  }
}

}  // namespace
}  // namespace clyde::blocks
