// The tf and ss blocks: the controllable canonical realisation reproduces
// its transfer function, matrices are read inline and from files, and every
// malformed argument is refused with a reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <complex>
#include <filesystem>
#include <fstream>

#include <Eigen/Dense>

#include "blocks/linear/state_space.hpp"
#include "blocks/linear/state_space_block.hpp"
#include "blocks/linear/transfer_function.hpp"

namespace clyde::test {
namespace {

using cd = std::complex<double>;

cd response(const interp::StateSpace& s, cd z) {
  Eigen::MatrixXcd K = -s.A.cast<cd>();
  K.diagonal().array() += z;
  return (s.C.cast<cd>() * K.partialPivLu().solve(s.B.cast<cd>()) + s.D.cast<cd>())(0, 0);
}

cd polynomial(const std::vector<double>& c, cd z) {
  cd v = 0;
  for (double x : c) v = v * z + x;
  return v;
}

TEST(Tf, TheControllableRealisationHasTheTransferFunction) {
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> cases = {
      {{1}, {1, 2, 5}},               // mass-spring-damper
      {{1, 2}, {1, 8, 19, 12}},       // third order with a zero
      {{2, -1, 3}, {4, 1, 2}},        // biproper, leading coefficient 4
      {{0, 0, 7}, {1, 0.5}},          // leading zeros of the numerator dropped
      {{3}, {2}},                     // a gain: no states
  };
  for (const auto& [num, den] : cases) {
    std::string error;
    const auto ss = blocks::controllable_realisation(num, den, error);
    ASSERT_TRUE(ss) << error;
    for (cd z : {cd(0, 0.3), cd(0, 2), cd(-0.7, 5), cd(0, 40)}) {
      const cd want = polynomial(num, z) / polynomial(den, z);
      EXPECT_LT(std::abs(response(*ss, z) - want), 1e-13 * std::abs(want)) << z;
    }
  }
}

TEST(Tf, RefusesWhatIsNoProperTransferFunction) {
  std::string error;
  EXPECT_FALSE(blocks::make_tf({"1 0 0", "1 1"}, error));
  EXPECT_EQ(error, "G must be proper: the numerator's degree (2) is above the denominator's (1)");
  EXPECT_FALSE(blocks::make_tf({"1", "0 0"}, error));
  EXPECT_EQ(error, "the denominator is zero");
  EXPECT_FALSE(blocks::make_tf({"1", "1 x"}, error));
  EXPECT_EQ(error, "the denominator: expected a number, not 'x'");
  EXPECT_FALSE(blocks::make_tf({"1"}, error));
  EXPECT_NE(error.find("tf(1, 1 2 5)"), std::string::npos) << error;
}

TEST(Tf, TheBlockEvaluatesItsRealisation) {
  std::string error;
  auto b = blocks::make_tf({"1 2", "1 3 2"}, error);  // (s + 2) / ((s + 1)(s + 2))
  ASSERT_TRUE(b) << error;
  std::vector<double> slots(b->variables().size());
  std::vector<uint32_t> slot_of(slots.size());
  for (size_t i = 0; i < slot_of.size(); ++i) slot_of[i] = static_cast<uint32_t>(i);
  interp::BlockValues v(slots.data(), slot_of.data());
  v.set(b->find("x1"), 0.5);
  v.set(b->find("x2"), -1);
  v.set(b->find("u"), 3);
  for (size_t u = 0; u < b->units().size(); ++u) b->evaluate(static_cast<int>(u), v);
  // A = [0 1; -2 -3], B = [0; 1], C = [2 1], D = 0.
  EXPECT_EQ(v.get(b->find("dx1")), -1);
  EXPECT_EQ(v.get(b->find("dx2")), -2 * 0.5 + 3 + 3);
  EXPECT_EQ(v.get(b->find("y")), 2 * 0.5 - 1);
  EXPECT_TRUE(interp::declaration_problems(*b).empty());
}

TEST(Ss, ReadsMatricesInlineWithDZeroWhenLeftOut) {
  std::string error;
  auto b = blocks::make_ss({"0 1; -5 -2", "0; 1", "1 0"}, error);
  ASSERT_TRUE(b) << error;
  const auto& m = dynamic_cast<const blocks::StateSpaceBlock&>(*b).matrices();
  EXPECT_EQ(m.A, (Eigen::MatrixXd(2, 2) << 0, 1, -5, -2).finished());
  EXPECT_EQ(m.D, Eigen::MatrixXd::Zero(1, 1));
  EXPECT_GE(b->find("u"), 0);
  EXPECT_GE(b->find("y"), 0);
  // Two inputs and outputs are numbered; y2 depends on u2 directly (D).
  auto mimo = blocks::make_ss({"-1 0; 0 -2", "1 0; 0 1", "1 1; 0 1", "0 0; 0 1"}, error);
  ASSERT_TRUE(mimo) << error;
  const auto& y2 = mimo->variables()[static_cast<size_t>(mimo->find("y2"))];
  EXPECT_EQ(y2.depends_on, std::vector<int>{mimo->find("u2")});
  EXPECT_TRUE(mimo->variables()[static_cast<size_t>(mimo->find("y1"))].depends_on.empty());
  EXPECT_TRUE(interp::declaration_problems(*mimo).empty());
}

TEST(Ss, RefusesMatricesThatDoNotFit) {
  std::string error;
  EXPECT_FALSE(blocks::make_ss({"0 1", "0; 1", "1 0"}, error));
  EXPECT_EQ(error, "A must be square, not 1 x 2");
  EXPECT_FALSE(blocks::make_ss({"0 1; -5 -2", "0; 1; 2", "1 0"}, error));
  EXPECT_EQ(error, "B needs a row per state (2), not 3 x 1");
  EXPECT_FALSE(blocks::make_ss({"0 1; -5", "0; 1", "1 0"}, error));
  EXPECT_EQ(error, "A: row 2 of '0 1; -5' has 1 numbers, row 1 has 2");
  EXPECT_FALSE(blocks::make_ss({"0 1; -5 -2", "0; 1", "1 0", "0 0"}, error));
  EXPECT_EQ(error, "D needs a row per output and a column per input (1 x 1), not 1 x 2");
  EXPECT_FALSE(blocks::make_ss({"1", "2"}, error));
  EXPECT_NE(error.find("ss(0 1; -5 -2, 0; 1, 1 0)"), std::string::npos) << error;
}

class SsFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("clyde-ss-" + std::to_string(::getpid()) + "-" +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".ss");
    std::ofstream(path) << text;
    paths_.push_back(path);
    return path.string();
  }
  void TearDown() override {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  std::vector<std::filesystem::path> paths_;
};

TEST_F(SsFile, ReadsNamedMatricesOverSeveralLines) {
  const std::string path = write("\" the mass-spring-damper\nA\n 0  1\n-5 -2\nB: 0; 1\nC = 1 0  # position\n");
  std::string error;
  auto b = blocks::make_ss({path}, error);
  ASSERT_TRUE(b) << error;
  const auto& m = dynamic_cast<const blocks::StateSpaceBlock&>(*b).matrices();
  EXPECT_EQ(m.A, (Eigen::MatrixXd(2, 2) << 0, 1, -5, -2).finished());
  EXPECT_EQ(m.B, (Eigen::MatrixXd(2, 1) << 0, 1).finished());
  EXPECT_EQ(m.C, (Eigen::MatrixXd(1, 2) << 1, 0).finished());
  EXPECT_EQ(m.D, Eigen::MatrixXd::Zero(1, 1));
}

TEST_F(SsFile, ErrorsNameTheFileAndLine) {
  std::string error;
  const std::string bad_name = write("A 1\nE 2\n");
  EXPECT_FALSE(blocks::make_ss({bad_name}, error));
  EXPECT_EQ(error, bad_name + ":2: expected a matrix name (A, B, C, D), not 'E'");
  const std::string missing = write("A -1\nB 1\n");
  EXPECT_FALSE(blocks::make_ss({missing}, error));
  EXPECT_EQ(error, missing + " gives no C (it needs A, B and C; D is zero when left out)");
  const std::string twice = write("A -1\nB 1\nC 1\nA 2\n");
  EXPECT_FALSE(blocks::make_ss({twice}, error));
  EXPECT_EQ(error, twice + ":4: A is given twice (first on line 1)");
  EXPECT_FALSE(blocks::make_ss({"/nonexistent/plant.ss"}, error));
  EXPECT_EQ(error, "cannot read the matrix file '/nonexistent/plant.ss'");
}

}  // namespace
}  // namespace clyde::test
