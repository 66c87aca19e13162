// Argument access for the command handlers: words with macro arguments and
// $ references substituted, numbers, variable names, and failures placed
// at the argument they are about.
#include <algorithm>
#include <cctype>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "interpreter/session/command_table.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/argument_forms.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;


void CommandRunner::fail(uint32_t offset, const std::string& message, uint32_t length) {
  UserError e;
  e.diagnostics.error(src_, offset, message, length);
  throw e;
}

void CommandRunner::fail_arg(size_t i, const std::string& message) {
  const ast::CommandArg& a = cmd_.args[i];
  fail(a.offset, message, std::max<uint32_t>(1, a.end - a.offset));
}

void CommandRunner::need_args(size_t min, size_t max) {
  const CommandInfo* info = find_command(cmd_.verb.key);
  const std::string usage = info ? " (usage: " + std::string(info->usage) + ")" : "";
  if (cmd_.args.size() < min) fail(cmd_.end, "missing argument" + usage);
  if (cmd_.args.size() > max) fail_arg(max, "unexpected argument" + usage);
}

const Model& CommandRunner::model() {
  if (!s_.model()) fail(cmd_.offset, "no systems are loaded; load them first with 'syst FILE ...'",
                       cmd_.verb.length());
  return *s_.model();
}

std::string CommandRunner::word(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  if (a.kind == ast::CommandArg::Kind::Assignment)
    fail_arg(i, "unexpected assignment here");
  if (a.kind == ast::CommandArg::Kind::Quoted) return expand(i, a.text);
  if (const std::string* actual = s_.macro_argument(ast::lower(a.text))) return *actual;
  return expand(i, a.text);
}

// $name and ${name} in a word or a quoted string stand for a macro
// argument's text or a variable's value (`export out/run$i.csv`); $$ is a
// dollar sign. lang parses the template; here the names get their values.
std::string CommandRunner::expand(size_t i, const std::string& text) {
  if (text.find('$') == std::string::npos) return text;
  const std::optional<ast::WordTemplate> t = parse_arg(i, text, parse_word_template);
  std::string out;
  for (const ast::TemplatePiece& piece : t->pieces) {
    if (piece.kind == ast::TemplatePiece::Kind::Text) {
      out += piece.text;
      continue;
    }
    const std::string& key = piece.name.key;
    if (const std::string* actual = s_.macro_argument(key))
      out += *actual;
    else if (auto v = s_.macro_variable(key))
      out += format_number(*v);
    else
      fail_arg(i, "'$" + piece.name.text + "' names no macro argument or variable");
  }
  return out;
}

double CommandRunner::value_of(const ast::Expr& e) {
  Diagnostics diags;
  NameLookup lookup = [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, src_, d); };
  auto v = evaluate_constant(e, src_, lookup, diags);
  if (!v) throw UserError{diags};
  return *v;
}

double CommandRunner::number(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  if (a.kind != ast::CommandArg::Kind::Word) fail_arg(i, "expected a number");
  Diagnostics diags;
  auto expr = parse_expression(src_, a.offset, a.end, diags);
  if (!expr) throw UserError{diags};
  return value_of(*expr);
}

int CommandRunner::variable(std::string_view name, std::string_view system, uint32_t offset,
                            uint32_t length) {
  const Model& m = model();
  const std::string key = ast::lower(name);
  if (!system.empty()) {
    const int s = m.find_system(ast::lower(system));
    if (s < 0) {
      std::vector<std::string> names;
      for (const auto& sys : m.systems()) names.push_back(sys->name);
      fail(offset, "no system named '" + std::string(system) + "'" +
                       did_you_mean(system, names) + "; loaded: " + join(names),
           length);
    }
    const int v = m.find_variable(key, s);
    if (v < 0) {
      std::vector<std::string> names;
      for (const Variable& var : m.systems()[s]->vars) names.push_back(var.name);
      fail(offset, m.systems()[s]->name + " has no variable '" + std::string(name) + "'" +
                       did_you_mean(name, names),
           length);
    }
    return v;
  }
  const std::vector<int> found = m.resolve_name(key);
  if (s_.names_time(key))
    fail(offset, "'t' is the time, which '" + cmd_.verb.text + "' does not take", length);
  if (found.empty()) {
    std::vector<std::string> names;
    for (const ModelVariable& v : m.variables()) names.push_back(v.name);
    fail(offset, "no variable named '" + std::string(name) + "'" + did_you_mean(name, names),
         length);
  }
  if (found.size() > 1) {
    std::vector<std::string> q;
    for (int v : found) q.push_back(m.qualified_name(v));
    fail(offset, "'" + std::string(name) + "' is a variable of several systems: " + join(q) +
                     "; name one of them",
         length);
  }
  return found[0];
}

int CommandRunner::variable(const ast::Ref& ref, uint32_t) {
  const uint32_t len = ref.system ? ref.system->offset + ref.system->length() + 1 - ref.name.offset
                                  : ref.name.length();
  return variable(ref.name.text, ref.system ? ref.system->text : std::string(), ref.name.offset, len);
}

int CommandRunner::variable(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  const std::optional<ast::Ref> ref = parse_arg(i, word(i), parse_reference);
  return variable(ref->name.text, ref->system ? ref->system->text : std::string(), a.offset,
                  std::max<uint32_t>(1, a.end - a.offset));
}

int CommandRunner::variable_or_time(size_t i) {
  if (s_.model() && s_.names_time(ast::lower(word(i)))) return kTime;
  return variable(i);
}

namespace {

// Commands that, given no arguments, repeat their last ones (as SIMNON's
// did; `simu` keeps its own last interval).
bool repeats_arguments(std::string_view verb) {
  return verb == "plot" || verb == "hcopy" || verb == "freq" || verb == "export";
}

// A word as it would be typed: quoted when it has a blank or a quote.
std::string typed(const std::string& word, bool quoted) {
  if (!quoted && word.find_first_of(" \t'\"") == std::string::npos && !word.empty()) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void CommandRunner::execute() {
  const CommandInfo* info = find_command(cmd_.verb.key);
  if (!info->handler)
    fail(cmd_.offset, "'" + cmd_.verb.text + "' works in macros and command files", cmd_.verb.length());
  const bool repeating = repeats_arguments(info->name);
  if (repeating && cmd_.args.empty()) {
    if (const std::string* last = s_.last_arguments(info->name)) {
      // The last arguments, as they were after substitution, as a command line of their own.
      auto src = std::make_shared<const Source>("<last " + std::string(info->name) + ">",
                                                std::string(info->name) + " " + *last);
      Diagnostics diags;
      const ast::CommandFile file = parse_command_file(src, diags);
      if (diags.has_errors() || file.commands.size() != 1) throw UserError{diags};
      CommandRunner(s_, file.commands[0], src).execute();
      return;
    }
  }
  // The words as the handler will see them, taken before it runs (a
  // handler may change what `$name` means, as LET does).
  std::string words;
  if (repeating)
    for (size_t i = 0; i < cmd_.args.size(); ++i) {
      const ast::CommandArg& a = cmd_.args[i];
      if (a.kind == ast::CommandArg::Kind::Assignment) break;
      words += (i ? " " : "") + typed(word(i), a.kind == ast::CommandArg::Kind::Quoted);
    }
  (this->*(info->handler))();
  if (repeating && !cmd_.args.empty()) s_.remember_arguments(info->name, words);
}

}  // namespace clyde::interp
