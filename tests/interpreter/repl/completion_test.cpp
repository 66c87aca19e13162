// What Tab offers after each command: method names after algor, blocks and
// the system files of CLYDE_PATH after syst, blocks after help, the words
// of simu, list and disp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "blocks/registry.hpp"
#include "interpreter/repl/completion.hpp"

namespace clyde::test {
namespace {

namespace fs = std::filesystem;

class Completion : public ::testing::Test {
 protected:
  void SetUp() override {
    blocks::register_all();
    lib_ = fs::temp_directory_path() / ("clyde-completion-" + std::to_string(::getpid()));
    fs::create_directories(lib_);
    std::ofstream(lib_ / "ThreeLinkSys.t") << "\" a system\n";
    std::ofstream(lib_ / "notes.txt") << "not a system\n";
    setenv("CLYDE_PATH", lib_.string().c_str(), 1);
    // An empty current directory, whose files the file-name completion would list.
    fs::create_directories(lib_ / "here");
    old_cwd_ = fs::current_path();
    fs::current_path(lib_ / "here");
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    unsetenv("CLYDE_PATH");
    fs::remove_all(lib_);
  }
  std::vector<std::string> offered(const std::string& line) {
    return interp::complete(session_, line, line.size());
  }
  static bool has(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  }

  std::ostringstream out_, err_;
  interp::Session session_{out_, err_};
  fs::path lib_, old_cwd_;
};

TEST_F(Completion, AlgorOffersTheMethods) {
  EXPECT_EQ(offered("algor "), (std::vector<std::string>{"dopri45", "rkf45", "adams", "bdf", "rk4", "euler"}));
  EXPECT_EQ(offered("algor r"), (std::vector<std::string>{"rkf45", "rk4"}));
}

TEST_F(Completion, SystOffersBlocksAndTheSystemFilesOfTheSearchPath) {
  const auto s = offered("syst ");
  EXPECT_TRUE(has(s, "springbeam"));
  EXPECT_TRUE(has(s, "ThreeLinkSys")) << "found in CLYDE_PATH, named as syst names it";
  EXPECT_FALSE(has(s, "notes")) << "only .t files";
  EXPECT_EQ(offered("syst three"), (std::vector<std::string>{"ThreeLinkSys"}));
  EXPECT_TRUE(has(offered("thr"), "ThreeLinkSys")) << "a macro file is a command too";
}

TEST_F(Completion, CommandsOfferTheirOwnWords) {
  EXPECT_TRUE(has(offered("help spr"), "springbeam"));
  EXPECT_EQ(offered("simu c"), (std::vector<std::string>{"cont"}));
  EXPECT_EQ(offered("list so"), (std::vector<std::string>{"sorted"}));
  EXPECT_EQ(offered("disp ru"), (std::vector<std::string>{"runs"}));
}

}  // namespace
}  // namespace clyde::test
