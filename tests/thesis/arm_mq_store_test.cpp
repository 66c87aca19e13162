// `syst arm(mq)` stores M and Q computed at the stored points: each stored
// row's M_i_j and Q_i are exactly mass_matrix and bias at that row's q and
// qd (the block computes them at store points only, not in every
// right-hand side, and the values are the same).
#include <cmath>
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

TEST_F(ArmMqStore, AComputedTorqueControllerReadsMAndQWithoutALoop) {
  // tau = M (kp e - kd qd) + Q makes every joint q'' = kp e - kd qd: with kp =
  // kd = 4 (critically damped at 2 rad/s) from rest at 0, q_j(t) = r_j (1 -
  // (1 + 2t) e^(-2t)). M and Q depend on no torque, so this is no loop.
  write("ct.t", "CONNECTING SYSTEM ct\ntau1[arm] = M_1_1[arm]*(4*(0.3 - q1[arm]) - 4*qd1[arm]) + M_1_2[arm]*(4*(-0.5 - q2[arm]) - 4*qd2[arm]) + M_1_3[arm]*(4*(0.8 - q3[arm]) - 4*qd3[arm]) + Q_1[arm]\ntau2[arm] = M_2_1[arm]*(4*(0.3 - q1[arm]) - 4*qd1[arm]) + M_2_2[arm]*(4*(-0.5 - q2[arm]) - 4*qd2[arm]) + M_2_3[arm]*(4*(0.8 - q3[arm]) - 4*qd3[arm]) + Q_2[arm]\ntau3[arm] = M_3_1[arm]*(4*(0.3 - q1[arm]) - 4*qd1[arm]) + M_3_2[arm]*(4*(-0.5 - q2[arm]) - 4*qd2[arm]) + M_3_3[arm]*(4*(0.8 - q3[arm]) - 4*qd3[arm]) + Q_3[arm]\nEND\n");
  ASSERT_TRUE(run("syst arm(mq) ct\nerror 1e-10\nsimu 0 2 0.5")) << err();
  const double r[] = {0.3, -0.5, 0.8};
  const double t = 2, shape = 1 - (1 + 2 * t) * std::exp(-2 * t);
  for (int j = 0; j < 3; ++j) {
    const int c = results().column_of("q" + std::to_string(j + 1));
    ASSERT_GE(c, 0);
    EXPECT_NEAR(results().at(results().rows() - 1, static_cast<size_t>(c)), r[j] * shape, 1e-7) << j;
  }
}

}  // namespace
}  // namespace clyde::test
