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
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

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

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// Tokens: runs of number characters, and single other characters.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    const char* begin = line.c_str() + i;
    char* end = nullptr;
    const bool starts_number = std::isdigit(static_cast<unsigned char>(line[i])) ||
                               ((line[i] == '-' || line[i] == '.') && i + 1 < line.size() &&
                                (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '.'));
    if (starts_number) {
      std::strtod(begin, &end);
      if (end > begin) {
        out.emplace_back(begin, static_cast<const char*>(end));
        i += static_cast<size_t>(end - begin);
        continue;
      }
    }
    out.emplace_back(1, line[i]);
    ++i;
  }
  return out;
}

bool same_token(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* ea = nullptr;
  char* eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea);
  const double y = std::strtod(b.c_str(), &eb);
  if (*ea || *eb || a.empty() || b.empty()) return false;
  if (!std::isdigit(static_cast<unsigned char>(a.back())) || !std::isdigit(static_cast<unsigned char>(b.back())))
    return false;
  return std::fabs(x - y) <= 1e-9 + 1e-6 * std::max(std::fabs(x), std::fabs(y));
}

bool compare(const std::string& what, const std::string& expected, const std::string& actual) {
  const auto e = split_lines(expected), a = split_lines(actual);
  bool ok = e.size() == a.size();
  for (size_t i = 0; ok && i < e.size(); ++i) {
    const auto te = tokens(e[i]), ta = tokens(a[i]);
    ok = te.size() == ta.size();
    for (size_t k = 0; ok && k < te.size(); ++k) ok = same_token(te[k], ta[k]);
    if (!ok) {
      std::cerr << what << ": line " << i + 1 << " differs\n  expected: " << e[i]
                << "\n  actual:   " << a[i] << '\n';
      return false;
    }
  }
  if (!ok) {
    std::cerr << what << ": expected " << e.size() << " lines, got " << a.size() << "\n--- expected\n"
              << expected << "--- actual\n" << actual;
  }
  return ok;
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

  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(work.c_str()) != 0) _exit(127);
    const int in = open(stdin_file.c_str(), O_RDONLY);
    const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    setenv("CLYDE_PATH", "", 1);
    std::vector<char*> argv2;
    for (auto& a : args) argv2.push_back(a.data());
    argv2.push_back(nullptr);
    execv(argv2[0], argv2.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
