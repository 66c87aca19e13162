// Running the thesis scripts through the clyde binary, for the tests that
// check what they print: each in a fresh directory of its own, with
// scripts/thesis on the search path.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/run_process.hpp"

namespace clyde::test {

// Runs clyde with `args` in a new directory `work` (named after `tag`) and
// returns what it printed on stdout; a non-zero exit fails the test with
// its stderr.
inline std::string run_clyde(const std::string& tag, std::vector<std::string> args, std::filesystem::path& work) {
  namespace fs = std::filesystem;
  work = fs::temp_directory_path() / ("clyde-thesis-" + tag + "-" + std::to_string(getpid()));
  fs::create_directories(work);
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  args.insert(args.begin(), CLYDE_BINARY);
  const int rc = run_process(work, args, "/dev/null", (work / "stdout.txt").string(),
                             (work / "stderr.txt").string());
  unsetenv("CLYDE_PATH");
  std::ifstream in(work / "stdout.txt"), er(work / "stderr.txt");
  std::stringstream text, errors;
  text << in.rdbuf();
  errors << er.rdbuf();
  EXPECT_EQ(rc, 0) << errors.str();
  return text.str();
}

// scripts/thesis/NAME.t.
inline std::string run_script(const std::string& name, std::filesystem::path& work) {
  return run_clyde(name, {(std::filesystem::path(CLYDE_SOURCE_DIR) / "scripts/thesis" / (name + ".t")).string()},
                   work);
}

}  // namespace clyde::test
