// The macro control flow of command files and macro bodies: LABEL, GOTO,
// IF ... GOTO, FOR ... NEXT, run over a body of parsed commands. lang has
// parsed each of them into its form (ast::Command::form); this file only
// runs them.
#include <cmath>
#include <map>
#include <variant>

#include "interpreter/ops/const_eval.hpp"
#include "interpreter/session/session.hpp"

namespace clyde::interp {

namespace {

[[noreturn]] void fail_at(const CommandRef& c, uint32_t offset, const std::string& message,
                          uint32_t length = 1) {
  UserError e;
  e.diagnostics.error(c.file->source, offset, message, length);
  throw e;
}

bool is_control(const ast::Command& c) {
  return std::holds_alternative<ast::For>(c.form) || std::holds_alternative<ast::Next>(c.form) ||
         std::holds_alternative<ast::IfGoto>(c.form) || std::holds_alternative<ast::Goto>(c.form) ||
         std::holds_alternative<ast::Label>(c.form);
}

// The NEXT that closes the FOR at `pc`, counting nested loops; body.size()
// when there is none.
size_t matching_next(const std::vector<CommandRef>& body, size_t pc) {
  size_t depth = 0;
  for (size_t k = pc + 1; k < body.size(); ++k) {
    const ast::CommandForm& f = body[k].command().form;
    if (std::holds_alternative<ast::For>(f)) ++depth;
    if (std::holds_alternative<ast::Next>(f) && depth-- == 0) return k;
  }
  return body.size();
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
  for (size_t i = 0; i < body.size(); ++i)
    if (const auto* label = std::get_if<ast::Label>(&body[i].command().form))
      if (!labels.emplace(label->name.key, i).second)
        fail_at(body[i], label->name.offset, "a second label '" + label->name.text + "'",
                label->name.length());
  struct Loop {
    std::string var;
    double last, step;
    size_t start;  // the FOR command
  };
  std::vector<Loop> loops;
  auto value = [&](const CommandRef& c, const ast::Expr& e) {
    Diagnostics diags;
    auto v = evaluate_constant(
        e, c.file->source,
        [&](const ast::Ref& r, Diagnostics& d) { return name_value(r, c.file->source, d); }, diags);
    if (!v) throw UserError{diags};
    return *v;
  };
  auto jump = [&](const CommandRef& c, const ast::Name& label) {
    auto it = labels.find(label.key);
    if (it == labels.end()) fail_at(c, label.offset, "no label '" + label.text + "' here", label.length());
    return it->second;
  };

  bool ok = true;
  for (size_t pc = 0; pc < body.size() && !stopped_; ++pc) {
    const CommandRef& c = body[pc];
    const ast::Command& cmd = c.command();
    try {
      if (interrupt_) fail_at(c, cmd.offset, "interrupted", cmd.verb.length());
      if (defining_ || !is_control(cmd)) {
        execute(c);
        continue;
      }
      if (std::holds_alternative<ast::Label>(cmd.form)) continue;
      if (const auto* go = std::get_if<ast::Goto>(&cmd.form)) {
        pc = jump(c, go->label);
        continue;
      }
      if (const auto* cond = std::get_if<ast::IfGoto>(&cmd.form)) {
        if (value(c, *cond->condition) != 0) pc = jump(c, cond->label);
        continue;
      }
      if (const auto* loop = std::get_if<ast::For>(&cmd.form)) {
        const double first = value(c, *loop->first);
        const double last = value(c, *loop->last);
        const double by = loop->step ? value(c, *loop->step) : 1.0;
        if (by == 0 || !std::isfinite(by)) fail_at(c, loop->step_offset, "the STEP must not be 0");
        const size_t next = matching_next(body, pc);
        if (next == body.size())
          fail_at(c, cmd.offset,
                  body.size() == 1 ? "FOR works in macros and command files, where a NEXT can "
                                     "close it (a line typed alone has none)"
                                   : "FOR without NEXT",
                  cmd.verb.length());
        variables_[loop->var.key] = first;
        // A rounding slack of a millionth of a step, so `for x = 0 to 1 step 0.1` reaches 1.
        if ((by > 0 && first > last + 1e-6 * by) || (by < 0 && first < last + 1e-6 * by)) {
          pc = next;
          continue;
        }
        loops.push_back({loop->var.key, last, by, pc});
        continue;
      }
      const auto& next = std::get<ast::Next>(cmd.form);
      if (loops.empty())
        fail_at(c, cmd.offset,
                body.size() == 1 ? "NEXT works in macros and command files, after a FOR"
                                 : "NEXT without FOR",
                cmd.verb.length());
      Loop& loop = loops.back();
      if (next.var && next.var->key != loop.var)
        fail_at(c, next.var->offset, "NEXT " + next.var->text + " closes FOR " + loop.var,
                next.var->length());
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
