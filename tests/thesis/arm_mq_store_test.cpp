// `syst arm(mq)` stores M and Q computed at the stored points: each stored
// row's M_i_j and Q_i are exactly mass_matrix and bias at that row's q and
// qd (the block computes them at store points only, not in every
// right-hand side, and the values are the same).
#include <string>
#include <vector>

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm_block.hpp"
#include "blocks/registry.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class ArmMqStore : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
  }
};

TEST_F(ArmMqStore, StoredMAndQAreThoseOfTheStoredStates) {
  std::string store = "store";
  for (int i = 1; i <= 3; ++i) store += " q" + std::to_string(i) + " qd" + std::to_string(i);
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) store += " M_" + std::to_string(i) + "_" + std::to_string(j);
    store += " Q_" + std::to_string(i);
  }
  ASSERT_TRUE(run("syst arm(mq)\n" + store +
                  "\ninit q2: -1\ninit qd1: 0.5\npar tau3: 0.2\nsimu 0 2 0.05"))
      << err();
  const interp::Results& r = results();
  ASSERT_EQ(r.rows(), 41u);
  EXPECT_GT(r.rhs_calls, static_cast<long>(r.rows()));

  std::string error;
  const auto block = blocks::ArmBlock::make({"mq"}, error);
  const blocks::arm::Chain& chain = static_cast<const blocks::ArmBlock&>(*block).chain();
  blocks::arm::Workspace ws(chain);
  auto col = [&](const std::string& name) {
    const int c = r.column_of(name);
    EXPECT_GE(c, 0) << name;
    return static_cast<size_t>(c);
  };
  Eigen::MatrixXd m(3, 3);
  Eigen::VectorXd bias(3), q(3), qd(3);
  for (size_t row = 0; row < r.rows(); ++row) {
    for (int i = 0; i < 3; ++i) {
      q(i) = r.at(row, col("q" + std::to_string(i + 1)));
      qd(i) = r.at(row, col("qd" + std::to_string(i + 1)));
    }
    blocks::arm::mass_matrix(chain, ws, q, m);
    blocks::arm::bias(chain, ws, q, qd, bias);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        EXPECT_EQ(r.at(row, col("M_" + std::to_string(i + 1) + "_" + std::to_string(j + 1))),
                  m(i, j))
            << "row " << row;
      EXPECT_EQ(r.at(row, col("Q_" + std::to_string(i + 1))), bias(i)) << "row " << row;
    }
  }
}

}  // namespace
}  // namespace clyde::test
