// Command files and macros: reading and running them, defining macros
// (MACRO ... END), calling them with arguments, and dispatching a command
// to its handler.
#include <map>

#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/command_table.hpp"
#include "interpreter/session/search_path.hpp"
#include "interpreter/session/session.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/argument_forms.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxMacroDepth = 64;

// " a b: 2" of `MACRO two a b: 2`, as written.
std::string header_formals(const Source& src, const ast::Command& header) {
  if (header.args.size() < 2) return "";
  return " " + src.text().substr(header.args[1].offset, header.end - header.args[1].offset);
}

}  // namespace

bool Session::run_line(const std::string& text, const std::string& origin, int line) {
  return run_commands(std::make_shared<const Source>(origin, text, line), false);
}

bool Session::run_commands(const SourcePtr& source, bool keep_going) {
  if (frames_.empty()) interrupt_ = false;  // a new top-level command
  Diagnostics diags;
  auto file = std::make_shared<const ast::CommandFile>(parse_command_file(source, diags));
  bool ok = true;
  if (diags.has_errors()) {
    report(diags);
    if (!keep_going) return false;
    ok = false;
  }
  return execute_all(file, keep_going) && ok;
}

bool Session::load_command_file(const fs::path& path, bool keep_going) {
  std::string why;
  SourcePtr src = read_source_file(path.string(), why);
  if (!src) {
    err_ << "clyde: error: " << why << '\n';
    return false;
  }
  if (looks_like_system_file(*src)) {
    Diagnostics d;
    d.error(src, 0, "'" + path.string() + "' holds systems, not commands; load them with 'syst " +
                        path.stem().string() + "'");
    report(d);
    return false;
  }
  Diagnostics diags;
  auto file = std::make_shared<const ast::CommandFile>(parse_command_file(src, diags));
  if (diags.has_errors()) {
    report(diags);
    return false;
  }
  frames_.push_back(Frame{nullptr, {}, path.has_parent_path() ? path.parent_path() : fs::path(".")});
  const bool ok = execute_all(file, keep_going);
  frames_.pop_back();
  if (ok && defining_) {
    Diagnostics d;
    const CommandRef& h = defining_->header;
    d.error(h.file->source, h.command().offset,
            "'END' expected (to close 'MACRO " + defining_->name + "' at line " +
                std::to_string(h.file->source->locate(h.command().offset).line) + ")",
            h.command().verb.length());
    defining_.reset();
    report(d);
    return false;
  }
  return ok;
}

bool Session::run_script(const std::string& path) {
  std::map<std::string, Macro> before = macros_;
  if (!load_command_file(path, false)) return false;
  if (stopped_) return true;
  // A file of macro definitions only runs its macro (named like the file,
  // or the only one it defines).
  std::vector<std::string> defined;
  for (const auto& [key, m] : macros_)
    if (!before.count(key) && m.header.file && m.header.file->source->name() == path)
      defined.push_back(key);
  if (defined.empty()) return true;
  bool only_macros = true;
  {
    // Commands outside MACRO ... END make the file a plain script.
    const auto& file = macros_.at(defined[0]).header.file;
    int depth = 0;
    for (const ast::Command& c : file->commands) {
      if (c.verb.key == "macro") ++depth;
      else if (c.verb.key == "end") --depth;
      else if (depth == 0) only_macros = false;
    }
  }
  if (!only_macros) return true;
  std::string stem = ast::lower(fs::path(path).stem().string());
  const Macro* m = macros_.count(stem) ? &macros_.at(stem)
                   : defined.size() == 1 ? &macros_.at(defined[0])
                                         : nullptr;
  if (!m) return true;
  try {
    call_macro(*m, m->header);
  } catch (const UserError& e) {
    report(e.diagnostics);
    return false;
  }
  return true;
}

const Macro* Session::find_macro(const std::string& key, const CommandRef& call) {
  if (auto it = macros_.find(key); it != macros_.end()) return &it->second;
  // A macro file on the search path: NAME.t defining the macro NAME.
  if (auto path = find_on_path(call.command().verb.text, search_path())) {
    std::string why;
    SourcePtr src = read_source_file(path->string(), why);
    if (src && !looks_like_system_file(*src)) {
      // Running the file runs its commands: one that names itself would
      // recurse until the stack overflows.
      if (frames_.size() >= kMaxMacroDepth) {
        UserError e;
        e.diagnostics.error(call.file->source, call.command().offset,
                            "command files nested more than " + std::to_string(kMaxMacroDepth) +
                                " deep (does '" + path->string() + "' run itself?)",
                            call.command().verb.length());
        throw e;
      }
      // Its errors were reported where they are, in the file; one more at
      // each level of a nesting would repeat them.
      if (!load_command_file(*path, false)) throw UserError{};
      if (auto it = macros_.find(key); it != macros_.end()) return &it->second;
    }
  }
  return nullptr;
}

void Session::execute(const CommandRef& ref) {
  const ast::Command& cmd = ref.command();
  const SourcePtr& src = ref.file->source;
  const std::string& verb = cmd.verb.key;
  auto fail = [&](uint32_t offset, std::string msg, uint32_t len) {
    UserError e;
    e.diagnostics.error(src, offset, std::move(msg), len);
    throw e;
  };

  if (defining_) {
    if (verb == "end") {
      if (!cmd.args.empty()) fail(cmd.args[0].offset, "END takes no arguments", 1);
      Macro m = std::move(*defining_);
      defining_.reset();
      macros_[ast::lower(m.name)] = std::move(m);
    } else if (verb == "macro") {
      defining_.reset();
      fail(cmd.offset, "a MACRO inside a MACRO (END the first one before starting another)",
           cmd.verb.length());
    } else {
      defining_->body.push_back(ref);
    }
    return;
  }
  if (verb == "macro") {
    if (cmd.args.empty()) fail(cmd.end, "expected the macro's name after MACRO", 1);
    Macro m;
    m.header = ref;
    m.directory = frames_.empty() ? fs::path(".") : frames_.back().directory;
    for (size_t i = 0; i < cmd.args.size(); ++i) {
      const ast::CommandArg& a = cmd.args[i];
      // A formal with a default: `name: text` (the text of the value as written).
      const bool with_default = i > 0 && a.kind == ast::CommandArg::Kind::Assignment && a.target &&
                                !a.target->system && a.value;
      if (a.kind != ast::CommandArg::Kind::Word && !with_default)
        fail(a.offset, i == 0 ? "expected the macro's name" : "expected a name, or name: default",
             std::max<uint32_t>(1, a.end - a.offset));
      if (i == 0) {
        m.name = a.text;
      } else if (with_default) {
        m.formals.push_back(a.target->name.key);
        m.defaults.push_back(std::string(src->text().substr(a.value->offset, a.value->end - a.value->offset)));
      } else {
        m.formals.push_back(ast::lower(a.text));
        m.defaults.emplace_back();
      }
    }
    if (find_command(ast::lower(m.name)))
      fail(cmd.args[0].offset, "'" + m.name + "' is a command and cannot name a macro",
           static_cast<uint32_t>(m.name.size()));
    defining_ = std::move(m);
    return;
  }
  if (verb == "end") fail(cmd.offset, "END without MACRO", cmd.verb.length());

  if (find_command(verb)) {
    CommandRunner runner(*this, cmd, src);
    runner.execute();
    return;
  }
  if (const Macro* m = find_macro(verb, ref)) {
    call_macro(*m, ref);
    return;
  }
  std::vector<std::string> names;
  for (const CommandInfo& c : command_table()) names.emplace_back(c.name);
  for (const auto& [key, m] : macros_) names.push_back(m.name);
  fail(cmd.offset, "unknown command '" + cmd.verb.text + "'" + did_you_mean(cmd.verb.text, names) +
                       "; 'help' lists the commands",
       cmd.verb.length());
}

std::string Session::call_argument(const CommandRef& call, size_t i, const std::string& text) {
  const ast::CommandArg& a = call.command().args[i];
  auto fail = [&](const std::string& message) {
    UserError e;
    e.diagnostics.error(call.file->source, a.offset, message, a.end - a.offset);
    throw e;
  };
  Diagnostics diags;
  const auto own = std::make_shared<const Source>("<argument>", text);
  const std::optional<ast::WordTemplate> t =
      parse_word_template(own, 0, static_cast<uint32_t>(text.size()), diags);
  if (!t) fail((diags.all().empty() ? std::string("malformed") : diags.all().front().message) + " (in '" + text + "')");
  std::string out;
  for (const ast::TemplatePiece& piece : t->pieces) {
    if (piece.kind == ast::TemplatePiece::Kind::Text) {
      out += piece.text;
    } else if (const std::string* actual = macro_argument(piece.name.key)) {
      out += *actual;
    } else if (auto v = macro_variable(piece.name.key)) {
      out += format_number(*v);
    } else {
      fail("'$" + piece.name.text + "' names no macro argument or variable");
    }
  }
  return out;
}

void Session::call_macro(const Macro& macro, const CommandRef& call) {
  const ast::Command& cmd = call.command();
  const bool is_header = &call.command() == &macro.header.command();
  Frame frame{&macro, {}, macro.directory};
  const size_t given = is_header ? 0 : cmd.args.size();
  if (given > macro.formals.size()) {
    UserError e;
    e.diagnostics.error(call.file->source, cmd.args[macro.formals.size()].offset,
                        "the macro " + macro.name + " takes " +
                            count_text(static_cast<long long>(macro.formals.size()), "argument"),
                        1);
    throw e;
  }
  for (size_t i = 0; i < macro.formals.size(); ++i) {
    if (i < given) {
      std::string text = cmd.args[i].text;
      // An argument that is itself a formal of the calling macro passes on its value.
      if (!frames_.empty() && cmd.args[i].kind == ast::CommandArg::Kind::Word)
        if (auto it = frames_.back().arguments.find(ast::lower(text));
            it != frames_.back().arguments.end())
          text = it->second;
      if (text == cmd.args[i].text && text.find('$') != std::string::npos &&
          (cmd.args[i].kind == ast::CommandArg::Kind::Word || cmd.args[i].kind == ast::CommandArg::Kind::Quoted))
        text = call_argument(call, i, text);
      frame.arguments[macro.formals[i]] = text;
    } else if (macro.defaults[i]) {
      frame.arguments[macro.formals[i]] = *macro.defaults[i];
    } else {
      const ast::Command& h = macro.header.command();
      UserError e;
      e.diagnostics.error(call.file->source, is_header ? cmd.args[i + 1].offset : cmd.end,
                          "missing argument '" + h.args[i + 1].text + "' of the macro " + macro.name +
                              " (" + place(*macro.header.file->source, h.offset) + ": MACRO " +
                              macro.name + header_formals(*macro.header.file->source, h) + ")",
                          is_header ? static_cast<uint32_t>(h.args[i + 1].text.size()) : 1);
      throw e;
    }
  }
  if (frames_.size() >= kMaxMacroDepth) {
    UserError e;
    e.diagnostics.error(call.file->source, cmd.offset,
                        "macros nested more than " + std::to_string(kMaxMacroDepth) +
                            " deep (does " + macro.name + " call itself?)",
                        cmd.verb.length());
    throw e;
  }
  frames_.push_back(std::move(frame));
  struct Pop {
    std::vector<Frame>& f;
    ~Pop() { f.pop_back(); }
  } pop{frames_};
  run_body(macro.body, false);
}

}  // namespace clyde::interp
