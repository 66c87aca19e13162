// Runs one end-to-end case through the clyde binary and compares what it
// printed, its exit status and the files it wrote with a golden file.
// Numbers are compared with a tolerance (as SUNDIALS' answer files are), the
// rest of the text exactly.
//
//   golden_runner CLYDE CASES_DIR NAME
//
// The case is CASES_DIR/NAME.t (run as `clyde NAME.t`) or NAME.stdin (piped
// into `clyde`), or NAME.args (one argument per line, e.g. -e and a command).
// It runs in a fresh copy of CASES_DIR, so messages name files relative to
// it. The golden file NAME.golden holds
//   exit N
//   --- stdout
//   ...
//   --- stderr
//   ...
//   --- file out/x.csv        (any number of files the case must write)
//   ...
// With CLYDE_UPDATE_GOLDEN=1 the golden file is rewritten from the run.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "run_process.hpp"
#include "text_compare.hpp"

namespace fs = std::filesystem;
using clyde::test::compare;
using clyde::test::split_lines;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Golden {
  int exit = 0;
  std::string out, err;
  std::vector<std::pair<std::string, std::string>> files;
};

Golden read_golden(const fs::path& p) {
  Golden g;
  std::istringstream in(slurp(p));
  std::string line;
  std::string* section = nullptr;
  while (std::getline(in, line)) {
    if (line.rfind("exit ", 0) == 0 && !section) {
      g.exit = std::stoi(line.substr(5));
    } else if (line == "--- stdout") {
      section = &g.out;
    } else if (line == "--- stderr") {
      section = &g.err;
    } else if (line.rfind("--- file ", 0) == 0) {
      g.files.emplace_back(line.substr(9), "");
      section = &g.files.back().second;
    } else if (section) {
      *section += line + "\n";
    }
  }
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: golden_runner CLYDE CASES_DIR NAME\n";
    return 2;
  }
  const fs::path clyde = fs::absolute(argv[1]);
  const fs::path cases = fs::absolute(argv[2]);
  const std::string name = argv[3];
  const fs::path work = fs::temp_directory_path() / ("clyde-e2e-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  for (const auto& e : fs::directory_iterator(cases))
    if (e.is_regular_file()) fs::copy_file(e.path(), work / e.path().filename());

  std::vector<std::string> args = {clyde.string()};
  std::string stdin_file = "/dev/null";
  if (fs::exists(work / (name + ".t"))) {
    args.push_back(name + ".t");
  } else if (fs::exists(work / (name + ".stdin"))) {
    stdin_file = (work / (name + ".stdin")).string();
  } else if (fs::exists(work / (name + ".args"))) {
    for (const std::string& a : split_lines(slurp(work / (name + ".args")))) args.push_back(a);
  } else {
    std::cerr << "no case " << name << " in " << cases << '\n';
    return 2;
  }

  setenv("CLYDE_PATH", "", 1);
  const int code = clyde::test::run_process(work, args, stdin_file, (work / "stdout.txt").string(),
                                            (work / "stderr.txt").string());
  const std::string out = slurp(work / "stdout.txt"), err = slurp(work / "stderr.txt");

  const fs::path golden_path = cases / (name + ".golden");
  if (const char* u = std::getenv("CLYDE_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    Golden old = fs::exists(golden_path) ? read_golden(golden_path) : Golden{};
    std::ofstream g(golden_path);
    g << "exit " << code << "\n--- stdout\n" << out << "--- stderr\n" << err;
    for (const auto& [file, text] : old.files) g << "--- file " << file << '\n' << slurp(work / file);
    std::cerr << "updated " << golden_path << '\n';
    fs::remove_all(work);
    return 0;
  }
  const Golden g = read_golden(golden_path);
  bool ok = true;
  if (code != g.exit) {
    std::cerr << "exit status " << code << ", expected " << g.exit << '\n';
    ok = false;
  }
  ok = compare("stdout", g.out, out) && ok;
  ok = compare("stderr", g.err, err) && ok;
  for (const auto& [file, text] : g.files) {
    if (!fs::exists(work / file)) {
      std::cerr << "the case did not write " << file << '\n';
      ok = false;
      continue;
    }
    ok = compare(file, text, slurp(work / file)) && ok;
  }
  if (ok) fs::remove_all(work);
  else std::cerr << "(output kept in " << work << ")\n";
  return ok ? 0 : 1;
}
