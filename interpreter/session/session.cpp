#include "interpreter/session/session.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "interpreter/session/commands.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxMacroDepth = 64;
}

Session::Session(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}
Session::~Session() = default;

void Session::report(const Diagnostics& diags) { print(err_, diags); }

std::vector<std::string> Session::macro_names() const {
  std::vector<std::string> out;
  for (const auto& [key, m] : macros_) out.push_back(m.name);
  return out;
}

std::vector<fs::path> Session::search_path() const {
  std::vector<fs::path> dirs = {fs::path(".")};
  if (!frames_.empty() && frames_.back().directory != fs::path("."))
    dirs.push_back(frames_.back().directory);
  if (const char* p = std::getenv("CLYDE_PATH")) {
    std::stringstream ss(p);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.emplace_back(d);
  }
  return dirs;
}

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

bool Session::execute_all(const std::shared_ptr<const ast::CommandFile>& file, bool keep_going) {
  std::vector<CommandRef> body;
  for (size_t i = 0; i < file->commands.size(); ++i) body.push_back({file, i});
  try {
    return run_body(body, keep_going);
  } catch (const UserError& e) {
    report(e.diagnostics);
    return false;
  }
}

namespace {

[[noreturn]] void fail_at(const CommandRef& c, uint32_t offset, const std::string& message,
                          uint32_t length = 1) {
  UserError e;
  e.diagnostics.error(c.file->source, offset, message, length);
  throw e;
}

// The text of a command after its verb, for commands with their own syntax
// (LET, FOR, IF); offsets are kept so expressions report where they are.
std::string_view rest_of(const CommandRef& c) {
  const ast::Command& cmd = c.command();
  return std::string_view(c.file->source->text()).substr(cmd.rest_offset, cmd.end - cmd.rest_offset);
}

// Position of the whole word `word` (case-insensitive) in `text`, or npos.
size_t find_word(std::string_view text, std::string_view word, size_t from = 0) {
  const std::string lower_text = ast::lower(text);
  for (size_t at = lower_text.find(word, from); at != std::string::npos;
       at = lower_text.find(word, at + 1)) {
    const bool start = at == 0 || std::isspace(static_cast<unsigned char>(text[at - 1]));
    const size_t end = at + word.size();
    const bool stop = end == text.size() || std::isspace(static_cast<unsigned char>(text[end]));
    if (start && stop) return at;
  }
  return std::string_view::npos;
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

std::optional<double> Session::name_value(const ast::Ref& r, const SourcePtr& src,
                                          Diagnostics& diags) {
  if (!r.system) {
    if (!frames_.empty()) {
      const auto& args = frames_.back().arguments;
      if (auto it = args.find(r.name.key); it != args.end()) {
        // A macro argument stands for the text it was given.
        auto arg = std::make_shared<const Source>("<argument " + r.name.text + ">", it->second);
        Diagnostics inner;
        auto expr = parse_expression(arg, 0, static_cast<uint32_t>(it->second.size()), inner);
        std::optional<double> v;
        if (expr)
          v = evaluate_constant(*expr, arg,
                                [&](const ast::Ref& inner_ref, Diagnostics& d) {
                                  return name_value(inner_ref, arg, d);
                                },
                                inner);
        if (v) return v;
        diags.error(src, r.name.offset,
                    "the macro argument '" + r.name.text + "' = '" + it->second + "' is not a number",
                    r.name.length());
        return std::nullopt;
      }
    }
    if (auto it = variables_.find(r.name.key); it != variables_.end()) return it->second;
  }
  if (model_) {
    // A model variable: a parameter's setting, else its value at the end of
    // the last run (before one, a state's initial value).
    std::vector<int> found;
    if (r.system) {
      const int s = model_->find_system(r.system->key);
      const int v = model_->find_variable(r.name.key, s);
      if (v >= 0) found.push_back(v);
    } else {
      found = model_->resolve_name(r.name.key);
    }
    if (found.size() == 1) {
      const int v = found[0];
      const ModelVariable& mv = model_->variables()[v];
      if (mv.settable_by_par()) {
        auto it = parameters_.find(v);
        return it != parameters_.end() ? it->second : mv.default_value;
      }
      if (run_state_.valid) return mv.kind == VarKind::Time ? run_state_.t : run_state_.slots[mv.slot];
      if (mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState) {
        auto it = initial_values_.find(v);
        return it != initial_values_.end() ? it->second : mv.default_value;
      }
    }
  }
  diags.error(src, r.name.offset,
              "'" + r.name.text + "' has no value here (a command's numbers may use constants, "
              "macro arguments, LET variables and model variables)",
              r.name.length());
  return std::nullopt;
}

bool Session::run_body(const std::vector<CommandRef>& body, bool keep_going) {
  // Labels first, so that GOTO can jump forwards.
  std::map<std::string, size_t> labels;
  for (size_t i = 0; i < body.size(); ++i) {
    const ast::Command& c = body[i].command();
    if (c.verb.key != "label") continue;
    if (c.args.size() != 1 || !ast::is_identifier(c.args[0].text))
      fail_at(body[i], c.end, "LABEL takes one name");
    if (!labels.emplace(ast::lower(c.args[0].text), i).second)
      fail_at(body[i], c.args[0].offset, "a second label '" + c.args[0].text + "'",
              static_cast<uint32_t>(c.args[0].text.size()));
  }
  struct Loop {
    std::string var;
    double last, step;
    size_t start;  // the FOR command
  };
  std::vector<Loop> loops;
  auto value = [&](const CommandRef& c, uint32_t begin, uint32_t end) {
    Diagnostics diags;
    auto expr = parse_expression(c.file->source, begin, end, diags);
    if (!expr) throw UserError{diags};
    auto v = evaluate_constant(*expr, c.file->source,
                               [&](const ast::Ref& r, Diagnostics& d) {
                                 return name_value(r, c.file->source, d);
                               },
                               diags);
    if (!v) throw UserError{diags};
    return *v;
  };
  auto jump = [&](const CommandRef& c, const std::string& label, uint32_t offset) {
    auto it = labels.find(ast::lower(label));
    if (it == labels.end())
      fail_at(c, offset, "no label '" + label + "' here", static_cast<uint32_t>(label.size()));
    return it->second;
  };

  bool ok = true;
  for (size_t pc = 0; pc < body.size() && !stopped_; ++pc) {
    const CommandRef& c = body[pc];
    const ast::Command& cmd = c.command();
    const std::string& verb = cmd.verb.key;
    try {
      if (interrupt_) fail_at(c, cmd.offset, "interrupted", cmd.verb.length());
      if (defining_ || (verb != "label" && verb != "goto" && verb != "if" && verb != "for" &&
                        verb != "next")) {
        execute(c);
        continue;
      }
      const std::string_view rest = rest_of(c);
      const uint32_t base = cmd.rest_offset;
      if (verb == "label") continue;
      if (verb == "goto") {
        if (cmd.args.size() != 1) fail_at(c, cmd.end, "GOTO takes one label");
        pc = jump(c, cmd.args[0].text, cmd.args[0].offset);
        continue;
      }
      if (verb == "if") {
        const size_t at = find_word(rest, "goto");
        if (at == std::string_view::npos)
          fail_at(c, cmd.end, "expected 'GOTO label' after the condition of IF");
        const std::string label = trim(rest.substr(at + 4));
        if (!ast::is_identifier(label)) fail_at(c, base + static_cast<uint32_t>(at), "expected a label after GOTO");
        if (value(c, base, base + static_cast<uint32_t>(at)) != 0)
          pc = jump(c, label, base + static_cast<uint32_t>(rest.find(label, at)));
        continue;
      }
      if (verb == "for") {
        // FOR var = first TO last [STEP step]
        const size_t eq = rest.find('='), to = find_word(rest, "to"), step = find_word(rest, "step");
        const std::string var = eq == std::string_view::npos ? "" : trim(rest.substr(0, eq));
        if (!ast::is_identifier(var) || to == std::string_view::npos || to < eq)
          fail_at(c, cmd.rest_offset, "expected FOR name = first TO last [STEP step]");
        const double first = value(c, base + static_cast<uint32_t>(eq + 1), base + static_cast<uint32_t>(to));
        const size_t last_end = step == std::string_view::npos ? rest.size() : step;
        const double last = value(c, base + static_cast<uint32_t>(to + 2), base + static_cast<uint32_t>(last_end));
        const double by = step == std::string_view::npos
                              ? 1.0
                              : value(c, base + static_cast<uint32_t>(step + 4), cmd.end);
        if (by == 0 || !std::isfinite(by)) fail_at(c, base + static_cast<uint32_t>(step), "the STEP must not be 0");
        // The matching NEXT, counting nested loops.
        size_t depth = 0, next = body.size();
        for (size_t k = pc + 1; k < body.size(); ++k) {
          const std::string& v = body[k].command().verb.key;
          if (v == "for") ++depth;
          if (v == "next" && depth-- == 0) {
            next = k;
            break;
          }
        }
        if (next == body.size()) fail_at(c, cmd.offset, "FOR without NEXT", cmd.verb.length());
        variables_[ast::lower(var)] = first;
        // A rounding slack of a millionth of a step, so `for x = 0 to 1 step 0.1` reaches 1.
        if ((by > 0 && first > last + 1e-6 * by) || (by < 0 && first < last + 1e-6 * by)) {
          pc = next;
          continue;
        }
        loops.push_back({ast::lower(var), last, by, pc});
        continue;
      }
      // NEXT [var]
      if (loops.empty()) fail_at(c, cmd.offset, "NEXT without FOR", cmd.verb.length());
      Loop& loop = loops.back();
      if (!cmd.args.empty() && ast::lower(cmd.args[0].text) != loop.var)
        fail_at(c, cmd.args[0].offset, "NEXT " + cmd.args[0].text + " closes FOR " + loop.var,
                static_cast<uint32_t>(cmd.args[0].text.size()));
      double& v = variables_[loop.var];
      v += loop.step;
      if ((loop.step > 0 && v <= loop.last + 1e-6 * loop.step) ||
          (loop.step < 0 && v >= loop.last + 1e-6 * loop.step)) {
        pc = loop.start;
      } else {
        loops.pop_back();
      }
    } catch (const UserError& e) {
      if (!keep_going) throw;
      report(e.diagnostics);
      ok = false;
    }
  }
  return ok;
}

const Macro* Session::find_macro(const std::string& key, const CommandRef& call) {
  if (auto it = macros_.find(key); it != macros_.end()) return &it->second;
  // A macro file on the search path: NAME.t defining the macro NAME.
  if (auto path = find_on_path(call.command().verb.text, search_path())) {
    std::string why;
    SourcePtr src = read_source_file(path->string(), why);
    if (src && !looks_like_system_file(*src)) {
      if (!load_command_file(*path, false)) {
        UserError e;
        e.diagnostics.error(call.file->source, call.command().offset,
                            "the macro file '" + path->string() + "' failed to load",
                            call.command().verb.length());
        throw e;
      }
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
      if (a.kind != ast::CommandArg::Kind::Word)
        fail(a.offset, "expected a name", std::max<uint32_t>(1, a.end - a.offset));
      if (i == 0)
        m.name = a.text;
      else
        m.formals.push_back(ast::lower(a.text));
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

void Session::call_macro(const Macro& macro, const CommandRef& call) {
  const ast::Command& cmd = call.command();
  const bool is_header = &call.command() == &macro.header.command();
  Frame frame{&macro, {}, macro.directory};
  const size_t given = is_header ? 0 : cmd.args.size();
  if (given > macro.formals.size()) {
    UserError e;
    e.diagnostics.error(call.file->source, cmd.args[macro.formals.size()].offset,
                        "the macro " + macro.name + " takes " + std::to_string(macro.formals.size()) +
                            " argument" + (macro.formals.size() == 1 ? "" : "s"),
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
      frame.arguments[macro.formals[i]] = text;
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
