#include "interpreter/repl/completion.hpp"

#include <algorithm>
#include <filesystem>

#include "interpreter/compile/model.hpp"
#include "interpreter/repl/line_reader.hpp"
#include "interpreter/session/command_table.hpp"
#include "interpreter/solvers/integrator.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::interp {
namespace {

bool starts_with(const std::string& name, const std::string& prefix) {
  return name.size() >= prefix.size() && ast::lower(name.substr(0, prefix.size())) == ast::lower(prefix);
}

// System and macro files (NAME.t) in the search path's directories other
// than the current one (whose files the file-name completion lists), as
// `syst` and a macro call name them: without the directory and the .t.
std::vector<std::string> files_on_path(const Session& session) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const fs::path& dir : session.search_path()) {
    if (dir == ".") continue;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".t") out.push_back(it->path().stem().string());
  }
  return out;
}

}  // namespace

std::vector<std::string> complete(const Session& session, const std::string& line, size_t cursor) {
  const size_t start = completion_word_start(line, cursor);
  std::string word = line.substr(start, cursor - start);
  const bool quoted = !word.empty() && (word[0] == '\'' || word[0] == '"');
  if (quoted) word.erase(0, 1);
  std::vector<std::string> out;
  auto add = [&](const std::string& name) {
    if (starts_with(name, word) && std::find(out.begin(), out.end(), name) == out.end())
      out.push_back(name);
  };
  const size_t first = line.find_first_not_of(" \t");
  if (first == std::string::npos || first >= start) {  // the command itself
    for (const CommandInfo& c : command_table()) add(std::string(c.name));
    add("macro");
    for (const std::string& m : session.macro_names()) add(m);
    for (const std::string& m : files_on_path(session)) add(m);
    return out;
  }
  if (start > 0 && line[start - 1] == '[') {  // x[sys: the loaded systems
    if (session.model())
      for (const auto& sys : session.model()->systems()) add(sys->name + "]");
    return out;
  }
  const size_t verb_end = line.find_first_of(" \t", first);
  const std::string verb = ast::lower(line.substr(first, verb_end - first));
  const bool files = verb == "syst" || verb == "export" || verb == "hcopy" || verb == "list" ||
                     verb == "get" || verb == "save" || verb == "import" || quoted;
  if (verb == "help") {
    for (const CommandInfo& c : command_table()) add(std::string(c.name));
    for (const std::string& b : block_type_names()) add(b);
    return out;
  }
  if (verb == "algor") {
    for (std::string_view m : method_names()) add(std::string(m));
    return out;
  }
  if (verb == "syst") {
    for (const std::string& b : block_type_names()) add(b);
    for (const std::string& f : files_on_path(session)) add(f);
  }
  if (verb == "simu") add("cont");
  if (verb == "list") add("sorted");
  if (!files && session.model())
    for (const ModelVariable& v : session.model()->variables()) add(v.name);
  if (verb == "disp") {
    add("solver");
    add("events");
    add("runs");
    add("linear");
  }
  // A linear analysis's columns (dB, phase, ...) are no model variables.
  if ((verb == "plot" || verb == "show" || verb == "ashow" || verb == "export") && session.results() &&
      !session.results()->analysis.empty())
    for (const std::string& n : session.results()->names) add(n);
  if (files || out.empty())
    for (const std::string& f : complete_file_names(word))
      out.push_back(f.find(' ') != std::string::npos || quoted
                        ? "'" + f + (f.ends_with("/") ? "" : "'")
                        : f);
  return out;
}

}  // namespace clyde::interp
