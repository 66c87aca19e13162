// SAVE writes the current parameters and initial values as PAR and INIT
// commands; GET runs such a file (and only such commands), all or nothing.
#include <fstream>
#include <sstream>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/search_path.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

// SAVE writes the current parameters and initial values as PAR and INIT
// commands; GET runs such a file (and only such commands), all or nothing.
void CommandRunner::save() {
  need_args(1, 1);
  const Model& m = model();
  fs::path path(word(0));
  if (!path.has_extension()) path += ".par";
  std::ostringstream text;
  text << "\" parameters and initial values, written by save; read them back with get\n";
  // Parameters first, then initial values.
  for (int pass = 0; pass < 2; ++pass)
  for (size_t v = 0; v < m.variables().size(); ++v) {
    const ModelVariable& mv = m.variables()[v];
    const bool state = mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState;
    if (pass == 0 ? !mv.settable_by_par() : !state) continue;
    text << (mv.settable_by_par() ? "par " : "init ") << m.qualified_name(static_cast<int>(v)) << ": "
         << format_number(s_.setting(static_cast<int>(v))) << '\n';
  }
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out << text.str();
  out.close();
  if (!out) fail_arg(0, "cannot write '" + path.string() + "'");
}

void CommandRunner::get() {
  need_args(1, 1);
  model();
  std::string name = word(0);
  std::optional<fs::path> found = find_on_path(name, s_.search_path());
  if (!found && !fs::path(name).has_extension()) found = find_on_path(name + ".par", s_.search_path());
  if (!found) fail_arg(0, "cannot find '" + name + "' (nor " + name + ".par)");
  std::string why;
  SourcePtr src = read_source_file(found->string(), why);
  if (!src) fail_arg(0, why);
  Diagnostics diags;
  auto file = std::make_shared<const ast::CommandFile>(parse_command_file(src, diags));
  if (diags.has_errors()) throw UserError{diags};
  for (const ast::Command& c : file->commands)
    if (c.verb.key != "par" && c.verb.key != "init") {
      UserError e;
      e.diagnostics.error(src, c.offset, "a parameter file holds only PAR and INIT commands",
                          c.verb.length());
      throw e;
    }
  // All or nothing: a bad line leaves the settings as they were.
  const Overrides params = s_.parameters(), inits = s_.initial_values();
  try {
    for (size_t i = 0; i < file->commands.size(); ++i) {
      CommandRunner r(s_, file->commands[i], src);
      r.execute();
    }
  } catch (const UserError&) {
    s_.restore_settings(params, inits);
    throw;
  }
}

}  // namespace clyde::interp
