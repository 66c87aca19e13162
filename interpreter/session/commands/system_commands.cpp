// Loading systems: SYST (system files, native blocks, CSV data), IMPORT,
// and LIST (the sorted model or a file).
#include <filesystem>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/search_path.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

fs::path CommandRunner::find_file(const std::string& name, std::string_view kind, uint32_t offset) {
  const std::vector<fs::path> dirs = s_.search_path();
  if (auto found = find_on_path(name, dirs)) return *found;
  const auto length = static_cast<uint32_t>(name.size());
  if (auto dir = find_directory_named(name, dirs))
    fail(offset, "'" + dir->string() + "' is a directory, not a " + std::string(kind), length);
  std::vector<std::string> shown;
  for (const auto& d : dirs) shown.push_back(d.string());
  const std::vector<std::string> names = candidate_names(name);
  fail(offset, "cannot find " + std::string(kind == "data file" ? "the " : "a ") + std::string(kind) +
                   " '" + name + "' (looked for " + join(names, " and ") + " in " + join(shown) + ")",
       length);
}

// `[NAME=]BLOCK[(ARG,...)]`: a native block, named NAME (default: BLOCK),
// made from its arguments; an argument naming a file on the search path is
// passed as that file's path.
CheckedSystemPtr CommandRunner::block(size_t i, const std::string& spec) {
  std::string name, rest = spec;
  if (auto eq = spec.find('='); eq != std::string::npos) {
    name = spec.substr(0, eq);
    rest = spec.substr(eq + 1);
  }
  std::string type_text = rest;
  std::vector<std::string> args;
  if (auto open = rest.find('('); open != std::string::npos) {
    if (rest.back() != ')') fail_arg(i, "expected ')' to close the block's arguments in '" + spec + "'");
    type_text = rest.substr(0, open);
    std::stringstream ss(rest.substr(open + 1, rest.size() - open - 2));
    for (std::string a; std::getline(ss, a, ',');)
      if (!a.empty()) args.push_back(a);
  }
  const std::string type = ast::lower(type_text);
  const BlockType* bt = find_block_type(type);
  if (!bt) {
    std::vector<std::string> names = block_type_names();
    fail_arg(i, "no block named '" + type_text + "'" + did_you_mean(type, names) + "; blocks: " +
                    join(names, " "));
  }
  if (name.empty()) name = type_text;
  for (std::string& a : args)
    if (auto found = find_on_path(a, s_.search_path()); found && a.find('.') != std::string::npos)
      a = found->string();
  std::string error;
  std::unique_ptr<Block> made = bt->make(args, error);
  if (!made) fail_arg(i, "the block " + bt->name + " cannot be made: " + error);
  return block_system(std::move(made), name, bt->name);
}

// `[NAME=]FILE.csv`: measured data as a system named NAME (default: the
// file's stem).
CheckedSystemPtr CommandRunner::imported(size_t i, const std::string& spec) {
  std::string name, file = spec;
  if (auto eq = spec.find('='); eq != std::string::npos) {
    name = spec.substr(0, eq);
    file = spec.substr(eq + 1);
  }
  const fs::path path = find_file(file, "data file", cmd_.args[i].offset);
  if (name.empty()) name = path.stem().string();
  // The interpreter finds blocks only through the registry: `import` is one.
  const BlockType* importer = find_block_type("import");
  if (!importer) fail_arg(i, "importing data needs the native blocks, which this program was built without");
  std::string error;
  std::unique_ptr<Block> b = importer->make({path.string()}, error);
  if (!b) fail_arg(i, "cannot import '" + path.string() + "':\n" + error);
  return block_system(std::move(b), name, "import " + path.filename().string());
}

// A block or data system made by argument i joins `systems` under a name
// none of them has (the model would refuse it at a place with no text).
void CommandRunner::add_made(std::vector<CheckedSystemPtr>& systems, CheckedSystemPtr made, size_t i) {
  for (const CheckedSystemPtr& s : systems)
    if (s->key == made->key)
      fail_arg(i, "another system is named '" + made->name + "'; give this one its own name: NAME=" +
                      word(i));
  systems.push_back(std::move(made));
}

bool CommandRunner::is_csv(const std::string& spec) {
  const std::string l = ast::lower(spec);
  return l.size() > 4 && l.compare(l.size() - 4, 4, ".csv") == 0;
}

void CommandRunner::import() {
  need_args(1, 1);
  const std::string spec = word(0);
  if (!is_csv(spec)) fail_arg(0, "import reads a .csv file (a header row of names, time first)");
  std::vector<CheckedSystemPtr> systems = s_.systems();
  add_made(systems, imported(0, spec), 0);
  s_.load(std::move(systems), true);
}

void CommandRunner::syst() {
  need_args(1, 1000);
  Diagnostics diags;
  std::vector<CheckedSystemPtr> systems;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const std::string name = word(i);
    if (is_csv(name)) {
      add_made(systems, imported(i, name), i);
      continue;
    }
    const bool block_spec = name.find('=') != std::string::npos || name.find('(') != std::string::npos;
    const bool on_path = find_on_path(name, s_.search_path()).has_value();
    if (block_spec || (!on_path && find_block_type(ast::lower(name)))) {
      add_made(systems, block(i, name), i);
      continue;
    }
    if (!on_path)
      if (auto near = nearest_name(name, block_type_names()))
        fail_arg(i, "no system file '" + name + "' on the search path, and no block of that name "
                    "(did you mean the block '" + *near + "'?)");
    const fs::path path = find_file(name, "system file", cmd_.args[i].offset);
    std::string why;
    SourcePtr src = read_source_file(path.string(), why);
    if (!src) fail_arg(i, why);
    // A misspelt header or an empty file is reported by the parser, at its place.
    if (file_start(*src) == FileStart::Other)
      fail_arg(i, "'" + path.string() + "' holds no system (a system file starts with "
                                        "CONTINUOUS, DISCRETE or CONNECTING SYSTEM)");
    auto file = std::make_shared<ast::SystemFile>(parse_system_file(src, diags));
    for (auto& sys : check_systems(file, diags)) systems.push_back(sys);
  }
  diags.sort_by_place();
  if (diags.has_errors()) throw UserError{diags};
  s_.load(std::move(systems), false);
}

void CommandRunner::list() {
  need_args(0, 1);
  if (cmd_.args.empty() || ast::lower(word(0)) == "sorted") {
    s_.out() << model().sorted_listing();
    return;
  }
  const std::string name = word(0);
  const fs::path path = find_file(name, "file", cmd_.args[0].offset);
  std::string why;
  SourcePtr src = read_source_file(path.string(), why);
  if (!src) fail_arg(0, why);
  // A terminal shown raw bytes may be left in a strange state.
  if (src->text().find('\0') != std::string::npos)
    fail_arg(0, "'" + path.string() + "' is not a text file");
  s_.out() << src->text();
  if (!src->text().empty() && src->text().back() != '\n') s_.out() << '\n';
}

}  // namespace clyde::interp
