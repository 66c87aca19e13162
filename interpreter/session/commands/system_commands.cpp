// Loading systems: SYST (system files, native blocks, CSV data), IMPORT,
// and LIST (the sorted model or a file).
#include <filesystem>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/search_path.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/argument_forms.hpp"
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
CheckedSystemPtr CommandRunner::block(size_t i, const ast::BlockSpec& spec) {
  const std::string& type_text = spec.type.text;
  const BlockType* bt = find_block_type(spec.type.key);
  if (!bt) {
    std::vector<std::string> names = block_type_names();
    fail_arg(i, "no block named '" + type_text + "'" + did_you_mean(type_text, names) + "; blocks: " +
                    join(names, " "));
  }
  const std::string name = spec.alias ? spec.alias->text : type_text;
  std::vector<std::string> args;
  for (const ast::Text& a : spec.args) {
    const std::optional<fs::path> found = find_on_path(a.text, s_.search_path());
    args.push_back(found && a.text.find('.') != std::string::npos ? found->string() : a.text);
  }
  std::string error;
  std::unique_ptr<Block> made = bt->make(args, error);
  if (!made) fail_arg(i, "the block " + bt->name + " cannot be made: " + error);
  return block_system(std::move(made), name, bt->name);
}

// `[NAME=]FILE.csv`: measured data as a system named NAME (default: the
// file's stem).
CheckedSystemPtr CommandRunner::imported(size_t i, const ast::BlockSpec& spec) {
  const fs::path path = find_file(spec.file.text, "data file", cmd_.args[i].offset);
  const std::string name = spec.alias ? spec.alias->text : path.stem().string();
  // The interpreter finds blocks only through the registry: `import` is one.
  const BlockType* importer = find_block_type("import");
  if (!importer) fail_arg(i, "importing data needs the native blocks, which this program was built without");
  std::string error;
  std::unique_ptr<Block> b = importer->make({path.string()}, error);
  if (!b) fail_arg(i, "cannot import '" + path.string() + "':\n" + error);
  return block_system(std::move(b), name, "import " + path.filename().string());
}

namespace {

// "x=springbeam(3)" -> "springbeam(3)": what follows a leading NAME=.
std::string without_alias(const std::string& spec) {
  const size_t eq = spec.find('='), paren = spec.find('(');
  return eq != std::string::npos && eq < paren ? spec.substr(eq + 1) : spec;
}

}  // namespace

// A block or data system made by argument i joins `systems` under a name
// none of them has (the model would refuse it at a place with no text).
void CommandRunner::add_made(std::vector<CheckedSystemPtr>& systems, CheckedSystemPtr made, size_t i) {
  for (const CheckedSystemPtr& s : systems)
    if (s->key == made->key)
      fail_arg(i, "another system is named '" + made->name + "'; give this one its own name: NAME=" +
                      without_alias(word(i)));
  systems.push_back(std::move(made));
}


void CommandRunner::import() {
  need_args(1, 1);
  const std::optional<ast::BlockSpec> spec = parse_arg(0, word(0), parse_block_spec);
  if (spec->kind != ast::BlockSpec::Kind::File)
    fail_arg(0, "import reads a .csv file (a header row of names, time first)");
  std::vector<CheckedSystemPtr> systems = s_.systems();
  add_made(systems, imported(0, *spec), 0);
  s_.load(std::move(systems), true);
}

void CommandRunner::syst() {
  need_args(1, 1000);
  Diagnostics diags;
  std::vector<CheckedSystemPtr> systems;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const std::string name = word(i);
    if (name.empty()) fail_arg(i, "expected a system file, a block or FILE.csv, not an empty name");
    // NAME=TYPE(ARGS) and DATA.csv by their form; a bare name is a system
    // file on the search path, else a block; anything else a file's path.
    Diagnostics spec_errors;
    const auto text = std::make_shared<const Source>("<argument>", name);
    const std::optional<ast::BlockSpec> spec =
        parse_block_spec(text, 0, static_cast<uint32_t>(name.size()), spec_errors);
    if (spec && spec->kind == ast::BlockSpec::Kind::File) {
      add_made(systems, imported(i, *spec), i);
      continue;
    }
    const bool on_path = find_on_path(name, s_.search_path()).has_value();
    if (spec && (!spec->bare() || (!on_path && find_block_type(spec->type.key)))) {
      add_made(systems, block(i, *spec), i);
      continue;
    }
    if (!on_path)
      if (auto near = nearest_name(name, block_type_names()))
        fail_arg(i, "no system file '" + name + "' on the search path, and no block of that name "
                    "(did you mean the block '" + *near + "'?)");
    fs::path path;
    try {
      path = find_file(name, "system file", cmd_.args[i].offset);
    } catch (const UserError& e) {
      // Neither a file nor a well-formed block: say both.
      if (spec || spec_errors.all().empty()) throw;
      fail_arg(i, e.diagnostics.all().front().message + "; as a block, " + spec_errors.all().front().message);
    }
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
