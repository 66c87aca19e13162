// table: one column of a CSV file as a source, held from row to row (zoh) or
// linear between rows, checked against the file's numbers at, between,
// before and after its rows; its samples fall on the rows' times (+ delay)
// exactly; malformed arguments are refused with a reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "blocks/sources/table.hpp"
#include "tests/blocks/support/sampled_run.hpp"

namespace clyde::test {
namespace {

using blocks::test::SampledRun;

class Table : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("clyde-table-" + std::to_string(::getpid()) + ".csv")).string();
    std::ofstream(path_) << "t, u, y\n0.5, 1, 10\n1.5, 3, 20\n2.25, -2, 30\n4, 0.5, 40\n";
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::unique_ptr<interp::Block> table(std::vector<std::string> more) {
    more.insert(more.begin(), path_);
    std::string error;
    auto b = blocks::sources::make_table(more, error);
    EXPECT_TRUE(b) << error;
    return b;
  }
  std::string refused(std::vector<std::string> args) {
    std::string error;
    EXPECT_FALSE(blocks::sources::make_table(args, error));
    return error;
  }

  std::string path_;
  const std::vector<double> t_ = {0.5, 1.5, 2.25, 4};
  const std::vector<double> u_ = {1, 3, -2, 0.5};
};

TEST_F(Table, ZeroOrderHoldKeepsEachRowUntilTheNext) {
  SampledRun r(table({"u"}));
  r.at("gain") = 2;
  r.at("offset") = 0.25;
  ASSERT_EQ(r.start(0), "");
  EXPECT_EQ(r.at("y"), 2 * 1 + 0.25);  // before the first row: its value
  for (size_t i = 0; i < t_.size(); ++i) {
    r.advance_to(t_[i]);
    EXPECT_EQ(r.at("y"), 2 * u_[i] + 0.25) << "at row " << i;
    const double mid = i + 1 < t_.size() ? (t_[i] + t_[i + 1]) / 2 : 10;
    r.advance_to(mid);
    EXPECT_EQ(r.at("y"), 2 * u_[i] + 0.25) << "after row " << i;
  }
  EXPECT_EQ(r.sample_times(), (std::vector<double>{0, 0.5, 1.5, 2.25, 4}));
  EXPECT_EQ(r.next_sample(), std::numeric_limits<double>::infinity());
}

TEST_F(Table, LinearHoldInterpolatesAndStopsTheSolverAtEveryRow) {
  SampledRun r(table({"u", "linear"}));
  ASSERT_EQ(r.start(1), "");
  EXPECT_EQ(r.next_sample(), 1.5);
  r.advance_to(1.5);
  EXPECT_EQ(r.at("y"), 3);
  r.advance_to(2);
  EXPECT_DOUBLE_EQ(r.at("y"), 3 + (2 - 1.5) / (2.25 - 1.5) * (-2 - 3));
  r.advance_to(3);
  EXPECT_DOUBLE_EQ(r.at("y"), -2 + (3 - 2.25) / (4 - 2.25) * (0.5 + 2));
  r.advance_to(7);
  EXPECT_EQ(r.at("y"), 0.5);
  EXPECT_EQ(r.sample_times(), (std::vector<double>{1, 1.5, 2.25, 4}));
}

TEST_F(Table, DelayShiftsTheRows) {
  SampledRun r(table({"y", "zoh"}));
  r.at("delay") = 0.1;
  ASSERT_EQ(r.start(0), "");
  r.advance_to(1.5);
  EXPECT_EQ(r.at("y"), 10);  // row 1.5 applies from 1.6
  r.advance_to(1.6);
  EXPECT_EQ(r.at("y"), 20);
  EXPECT_EQ(r.sample_times(), (std::vector<double>{0, 0.5 + 0.1, 1.5 + 0.1}));
}

TEST_F(Table, ASampleInsideARowsIntervalTakesThatRow) {
  SampledRun r(table({"u"}));
  ASSERT_EQ(r.start(2.5), "");
  EXPECT_EQ(r.at("y"), -2);
  EXPECT_EQ(r.next_sample(), 4);
}

TEST_F(Table, RefusesWhatItCannotRead) {
  EXPECT_NE(refused({path_}).find("has 2 columns after time; name one (table("), std::string::npos);
  EXPECT_EQ(refused({path_, "w"}), path_ + " has no column 'w' (its columns: u y)");
  EXPECT_EQ(refused({path_, "linear", "u"}), "table: the hold (linear) comes last, after the column");
  EXPECT_EQ(refused({"/nonexistent/x.csv"}), "/nonexistent/x.csv: error: cannot open the file");
  EXPECT_NE(refused({}).find("table takes a CSV file"), std::string::npos);
}

TEST(TableOneColumn, NeedsNoColumnName) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("clyde-table1-" + std::to_string(::getpid()) + ".csv")).string();
  std::ofstream(path) << "time,w\n0,0\n1,2\n";
  std::string error;
  auto b = blocks::sources::make_table({path}, error);
  std::filesystem::remove(path);
  ASSERT_TRUE(b) << error;
  SampledRun r(std::move(b));
  ASSERT_EQ(r.start(0), "");
  r.advance_to(1);
  EXPECT_EQ(r.at("y"), 2);
}

}  // namespace
}  // namespace clyde::test
