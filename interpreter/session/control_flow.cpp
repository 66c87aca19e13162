// The macro control flow of command files and macro bodies: LABEL, GOTO,
// IF ... GOTO, FOR ... NEXT, run over a body of parsed commands.
#include <cctype>
#include <cmath>

#include "interpreter/ops/const_eval.hpp"
#include "interpreter/session/session.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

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

}  // namespace clyde::interp
