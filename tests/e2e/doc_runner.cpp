// Runs the examples of a Markdown document through the clyde binary, so that
// every example in docs/ is a test.
//
//   doc_runner CLYDE DOC.md
//
// In each section (a `##` heading) a fresh directory collects the files of
// blocks opened with ```clyde file=NAME.t (files given before the first
// section are copied into every section), and each block opened with
// ```session runs as one piped session: its lines starting with "> " are the
// commands, the other lines what Clyde prints (stdout and stderr together).
// Numbers compare within a tolerance, everything else exactly. A line
// `<!-- CLYDE_PATH=DIR -->` sets the search path of the sessions to DIR,
// relative to the repository (the document's folder's parent).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "run_process.hpp"
#include "text_compare.hpp"

namespace fs = std::filesystem;

namespace {

struct Session {
  int line = 0;  // of the opening fence
  std::string commands, expected;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: doc_runner CLYDE DOC.md\n";
    return 2;
  }
  const std::string clyde = fs::absolute(argv[1]).string();
  const fs::path doc = argv[2];
  std::ifstream in(doc);
  if (!in) {
    std::cerr << "cannot read " << doc << '\n';
    return 2;
  }
  const fs::path root = fs::temp_directory_path() / ("clyde-doc-" + doc.stem().string() + "-" +
                                                     std::to_string(getpid()));
  fs::remove_all(root);
  int section = 0, failures = 0, sessions = 0, line_no = 0;
  fs::path dir = root / "0";
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> shared;  // files before the first section
  std::string search_path;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.rfind("<!-- CLYDE_PATH=", 0) == 0 && line.size() > 20) {
      search_path = (fs::absolute(doc).parent_path().parent_path() / line.substr(16, line.size() - 20))
                        .lexically_normal()
                        .string();
      continue;
    }
    if (line.rfind("## ", 0) == 0) {
      dir = root / std::to_string(++section);
      fs::create_directories(dir);
      for (const auto& [name, text] : shared) std::ofstream(dir / name) << text;
      continue;
    }
    if (line.rfind("```", 0) != 0) continue;
    const std::string info = line.substr(3);
    const int start = line_no;
    std::string body;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.rfind("```", 0) == 0) break;
      body += line + "\n";
    }
    if (info.rfind("clyde file=", 0) == 0) {
      std::ofstream(dir / info.substr(11)) << body;
      if (section == 0) shared.emplace_back(info.substr(11), body);
    } else if (info == "session") {
      Session s;
      s.line = start;
      std::istringstream b(body);
      std::string l;
      while (std::getline(b, l)) {
        if (l.rfind("> ", 0) == 0 || l == ">")
          s.commands += (l.size() > 2 ? l.substr(2) : std::string()) + "\n";
        else
          s.expected += l + "\n";
      }
      ++sessions;
      std::ofstream(dir / "session.in") << s.commands;
      setenv("CLYDE_PATH", search_path.c_str(), 1);
      clyde::test::run_process(dir, {clyde}, (dir / "session.in").string(),
                               (dir / "session.out").string(), (dir / "session.out").string());
      std::ifstream o(dir / "session.out");
      std::ostringstream got;
      got << o.rdbuf();
      const std::string where = doc.string() + ":" + std::to_string(s.line);
      if (!clyde::test::compare(where, s.expected, got.str())) ++failures;
    }
  }
  std::cerr << doc << ": " << sessions << " sessions, " << failures << " failed\n";
  if (failures == 0) fs::remove_all(root);
  if (sessions == 0) {
    std::cerr << "no examples found\n";
    return 1;
  }
  return failures ? 1 : 0;
}
