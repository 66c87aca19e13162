// The sweep command: its table and kept runs bit for bit as the same runs
// made one by one with par/init and simu, a failed point reported while the
// others complete, points from a CSV file, an interrupt keeping what
// finished, and errors placed at what is wrong.
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "interpreter/session/sweep.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

// A bouncing decay: events, so that the runs are more than smooth curves.
constexpr const char* kBall =
    "CONTINUOUS SYSTEM ball\nSTATE h v\nDER dh dv\nOUTPUT h\ndh = v\ndv = -g - c*v\n"
    "WHEN h < 0 AND v < 0 THEN v = -e*v\ng: 9.81\nc: 0.1\ne: 0.8\nh: 1\nv: 0\nEND\n";

class Sweep : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    write("ball.t", kBall);
    ASSERT_TRUE(run("syst ball\nerror 1e-8")) << err();
  }
  const interp::Results& table() { return *session().results(); }
  double cell(const interp::Results& r, size_t row, const std::string& name) {
    const int c = r.column_of(name);
    EXPECT_GE(c, 0) << name;
    return r.at(row, static_cast<size_t>(c));
  }
};

TEST_F(Sweep, TheTableIsTheRunsMadeOneByOne) {
  ASSERT_TRUE(run("sweep e 0.5 0.9 5 h 1 2 3 -> h v simu 0 1 jobs 2")) << err();
  const interp::Results t = table();  // a copy: the runs below push it out
  ASSERT_EQ(t.rows(), 15u);
  EXPECT_EQ(t.time_name, "point");
  EXPECT_EQ(t.names, (std::vector<std::string>{"e", "h", "h_end", "h_min", "h_max", "v_end", "v_min", "v_max"}));
  // The first axis varies slowest.
  EXPECT_EQ(cell(t, 0, "e"), 0.5);
  EXPECT_EQ(t.at(2, 1), 2);
  EXPECT_EQ(cell(t, 3, "e"), 0.6);
  EXPECT_EQ(cell(t, 14, "e"), 0.9);
  for (size_t row = 0; row < t.rows(); ++row) {
    session().set_parameter(session().model()->find_variables("e")[0], t.at(row, 0));
    session().set_initial_value(session().model()->find_variables("h")[0], t.at(row, 1));
    ASSERT_TRUE(run("store h v\nsimu 0 1")) << err();
    const interp::Results& r = *session().results();
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < r.rows(); ++i) {
      lo = std::min(lo, r.at(i, 0));
      hi = std::max(hi, r.at(i, 0));
    }
    EXPECT_EQ(t.at(row, 2), r.at(r.rows() - 1, 0)) << "row " << row;  // bit for bit
    EXPECT_EQ(t.at(row, 3), lo);
    EXPECT_EQ(t.at(row, 4), hi);
    EXPECT_EQ(t.at(row, 5), r.at(r.rows() - 1, 1));
  }
}

TEST_F(Sweep, FewPointsAreKeptAsRunsIdenticalToSimu) {
  ASSERT_TRUE(run("simu 0 1.5 0.01\nsweep c 0 0.2 3 -> h jobs 2")) << err();
  EXPECT_EQ(out(), "sweep: 3 points on 2 threads; runs 2 to 4; table: run 5 (point c h_end h_min h_max)\n");
  ASSERT_EQ(session().runs().size(), 5u);
  // Runs 2..4, each against the same settings simulated alone.
  std::vector<std::shared_ptr<const interp::Results>> swept;
  for (size_t k = 1; k <= 3; ++k) swept.push_back(session().runs()[k].results);
  EXPECT_EQ(swept[2]->changed, std::vector<std::string>{"c = 0.2"});  // c = 0.1 is the default
  for (size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(run("par c: " + std::to_string(0.1 * static_cast<double>(k)) + "\nsimu")) << err();
    const interp::Results& r = *session().results();
    EXPECT_EQ(r.time, swept[k]->time);
    EXPECT_EQ(r.data, swept[k]->data) << "point " << k + 1;
    EXPECT_EQ(r.names, swept[k]->names);
  }
}

TEST_F(Sweep, AFailedPointIsReportedAndTheOthersComplete) {
  write("root.t", "CONTINUOUS SYSTEM root\nSTATE x\nDER dx\nTIME t\ndx = sqrt(a - t)\na: 2\nEND\n");
  ASSERT_TRUE(run("syst root\nsweep a 0.5 2 4 -> x simu 0 1")) << err();
  EXPECT_NE(out().find("sweep: point 1 (a = 0.5) failed: "), std::string::npos) << out();
  EXPECT_EQ(out().find("point 2"), std::string::npos) << out();
  const interp::Results& t = table();
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_TRUE(std::isnan(t.at(0, 1)));
  for (size_t row = 1; row < 4; ++row) EXPECT_TRUE(std::isfinite(t.at(row, 1))) << row;
}

TEST_F(Sweep, PointsComeFromACsvFile) {
  write("points.csv", "e, h\n0.5, 1\n0.7, 3\n");
  ASSERT_TRUE(run("sweep file points.csv -> h simu 0 1")) << err();
  const interp::Results& t = table();
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(1, 0), 0.7);
  EXPECT_EQ(t.at(1, 1), 3);
  // A CSV axis and a range make a grid.
  ASSERT_TRUE(run("sweep c 0 1 3 file points.csv -> h simu 0 1")) << err();
  EXPECT_EQ(table().rows(), 6u);
  write("bad.csv", "e, hh\n0.5, 1\n");
  EXPECT_FALSE(run("sweep file bad.csv -> h simu 0 1"));
  EXPECT_NE(err().find("bad.csv:1:4: error: no variable named 'hh' in the model"), std::string::npos) << err();
  write("bad2.csv", "e\n0.5\nx1\n");
  EXPECT_FALSE(run("sweep file bad2.csv -> h simu 0 1"));
  EXPECT_NE(err().find("bad2.csv:3:1: error: expected a number, found 'x1'"), std::string::npos) << err();
}

TEST_F(Sweep, AnInterruptKeepsThePointsThatFinished) {
  // Ctrl-C, as the prompt's signal handler gives it, once the sweep is under way.
  std::thread pull([&] {
    while (!session().simulating()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    session().interrupt_flag() = true;
  });
  write("osc.t", "CONTINUOUS SYSTEM osc\nSTATE p q\nDER dp dq\ndp = q\ndq = -w*w*p\nw: 1\np: 1\nq: 0\nEND\n");
  ASSERT_TRUE(run("syst osc\nsweep w 1 2 100000 -> p simu 0 100 jobs 2")) << err();
  pull.join();
  EXPECT_NE(out().find("sweep: interrupted; the "), std::string::npos) << out();
  const interp::Results& t = table();
  EXPECT_GT(t.rows(), 0u);
  EXPECT_LT(t.rows(), 100000u);
  for (size_t row = 0; row < t.rows(); ++row) EXPECT_TRUE(std::isfinite(t.at(row, 1)));
}

TEST_F(Sweep, ErrorsNameWhatIsWrong) {
  EXPECT_FALSE(run("sweep e 0.5 0.9 -> h simu 0 1"));
  EXPECT_NE(err().find("cmd:1:7: error: expected NAME FROM TO COUNT"), std::string::npos) << err();
  EXPECT_FALSE(run("sweep e 0.5 0.9 2.5 -> h simu 0 1"));
  EXPECT_NE(err().find("cmd:1:17: error: the count of values must be a whole number"), std::string::npos) << err();
  EXPECT_FALSE(run("sweep dh 0 1 2 -> h simu 0 1"));
  EXPECT_NE(err().find("'dh' is neither a parameter nor a state"), std::string::npos) << err();
  EXPECT_FALSE(run("sweep e 0 1 2 -> h"));
  EXPECT_NE(err().find("no interval to run over"), std::string::npos) << err();
  EXPECT_FALSE(run("sweep e 0 1 2 h"));
  EXPECT_NE(err().find("expected '->'"), std::string::npos) << err();
  EXPECT_FALSE(run("sweep e 0 1 2 -> h simu 0 1 jobs 0"));
  EXPECT_NE(err().find("cmd:1:34: error: the number of threads"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
