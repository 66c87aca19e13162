// A session over a private temporary directory, for tests that write system
// files, run commands and look at what came out.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "interpreter/compile/model.hpp"
#include "interpreter/session/session.hpp"

namespace clyde::test {

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("clyde-test-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    old_cwd_ = std::filesystem::current_path();
    std::filesystem::current_path(dir_);
  }
  void TearDown() override {
    std::filesystem::current_path(old_cwd_);
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // Runs command lines (one per line); true when all succeeded.
  bool run(const std::string& commands) {
    out_.str("");
    err_.str("");
    return session_.run_commands(std::make_shared<const Source>("cmd", commands), false);
  }
  std::string out() const { return out_.str(); }
  std::string err() const { return err_.str(); }

  // Value of a stored variable at the last row of the last results.
  double final_value(const std::string& name) {
    const interp::Results* r = session_.results();
    EXPECT_NE(r, nullptr);
    if (!r) return NAN;
    const int c = r->column_of(name);
    EXPECT_GE(c, 0) << name;
    if (c < 0 || r->rows() == 0) return NAN;
    return r->at(r->rows() - 1, static_cast<size_t>(c));
  }
  const interp::Results& results() { return *session_.results(); }
  interp::Session& session() { return session_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, old_cwd_;
  std::ostringstream out_, err_;
  interp::Session session_{out_, err_};
};

}  // namespace clyde::test
