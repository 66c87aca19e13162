// The macro control flow of command files and macro bodies: LABEL, GOTO,
// IF ... GOTO, FOR ... NEXT, run over a body of parsed commands. lang has
// parsed each of them into its form (ast::Command::form); this file only
// runs them.
#include <cmath>
#include <map>
#include <variant>

#include "interpreter/ops/const_eval.hpp"
#include "interpreter/session/session.hpp"
#include "interpreter/text/number_format.hpp"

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

// One run over a body: its labels, the open FOR loops and the command to
// run next.
class Session::BodyRun {
 public:
  BodyRun(Session& s, const std::vector<CommandRef>& body) : s_(s), body_(body) {
    // Labels first, so that GOTO can jump forwards.
    for (size_t i = 0; i < body.size(); ++i)
      if (const auto* label = std::get_if<ast::Label>(&body[i].command().form))
        if (!labels_.emplace(label->name.key, i).second)
          fail_at(body[i], label->name.offset, "a second label '" + label->name.text + "'",
                  label->name.length());
  }

  // Runs the control-flow command at pc and moves pc to the next one to run.
  void step(size_t& pc) {
    const CommandRef& c = body_[pc];
    const ast::CommandForm& form = c.command().form;
    if (const auto* go = std::get_if<ast::Goto>(&form)) {
      pc = jump(c, go->label);
    } else if (const auto* cond = std::get_if<ast::IfGoto>(&form)) {
      if (value(c, *cond->condition) != 0) pc = jump(c, cond->label);
    } else if (const auto* loop = std::get_if<ast::For>(&form)) {
      start_loop(*loop, pc);
    } else if (const auto* next = std::get_if<ast::Next>(&form)) {
      next_round(*next, pc);
    }
  }

 private:
  struct Loop {
    std::string var;
    double last, step;
    size_t start;  // the FOR command
  };

  double value(const CommandRef& c, const ast::Expr& e) {
    Diagnostics diags;
    auto v = evaluate_constant(
        e, c.file->source,
        [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, c.file->source, d); }, diags);
    if (!v) throw UserError{diags};
    return *v;
  }

  size_t jump(const CommandRef& c, const ast::Name& label) const {
    auto it = labels_.find(label.key);
    if (it == labels_.end()) fail_at(c, label.offset, "no label '" + label.text + "' here", label.length());
    return it->second;
  }

  void start_loop(const ast::For& loop, size_t& pc) {
    const CommandRef& c = body_[pc];
    const double first = value(c, *loop.first);
    const double last = value(c, *loop.last);
    const double by = loop.step ? value(c, *loop.step) : 1.0;
    if (by == 0 || !std::isfinite(by)) fail_at(c, loop.step_offset, "the STEP must not be 0");
    const size_t next = matching_next(body_, pc);
    if (next == body_.size())
      fail_at(c, c.command().offset,
              body_.size() == 1 ? "FOR works in macros and command files, where a NEXT can close it "
                                  "(a line typed alone has none)"
                                : "FOR without NEXT",
              c.command().verb.length());
    s_.set_macro_variable(loop.var.key, first);
    // A rounding slack of a millionth of a step, so `for x = 0 to 1 step 0.1` reaches 1.
    if ((by > 0 && first > last + 1e-6 * by) || (by < 0 && first < last + 1e-6 * by))
      pc = next;
    else
      loops_.push_back({loop.var.key, last, by, pc});
  }

  void next_round(const ast::Next& next, size_t& pc) {
    const CommandRef& c = body_[pc];
    if (loops_.empty())
      fail_at(c, c.command().offset,
              body_.size() == 1 ? "NEXT works in macros and command files, after a FOR" : "NEXT without FOR",
              c.command().verb.length());
    Loop& loop = loops_.back();
    if (next.var && next.var->key != loop.var)
      fail_at(c, next.var->offset, "NEXT " + next.var->text + " closes FOR " + loop.var, next.var->length());
    const double was = *s_.macro_variable(loop.var);
    const double v = was + loop.step;
    // A step below the variable's resolution (1 to 1e308 step 1e-308, or
    // step 1 past 2^53) leaves it where it is: the loop would never end.
    if (v == was)
      fail_at(c, c.command().offset,
              "the STEP " + format_number(loop.step) + " no longer changes " + loop.var + " (at " +
                  format_number(was) + "): the loop would never end",
              c.command().verb.length());
    s_.set_macro_variable(loop.var, v);
    if ((loop.step > 0 && v <= loop.last + 1e-6 * loop.step) ||
        (loop.step < 0 && v >= loop.last + 1e-6 * loop.step))
      pc = loop.start;
    else
      loops_.pop_back();
  }

  Session& s_;
  const std::vector<CommandRef>& body_;
  std::map<std::string, size_t> labels_;
  std::vector<Loop> loops_;
};

bool Session::run_body(const std::vector<CommandRef>& body, bool keep_going) {
  BodyRun flow(*this, body);
  bool ok = true;
  for (size_t pc = 0; pc < body.size() && !stopped_; ++pc) {
    const CommandRef& c = body[pc];
    const ast::Command& cmd = c.command();
    try {
      if (interrupt_) fail_at(c, cmd.offset, "interrupted", cmd.verb.length());
      if (defining_ || !is_control(cmd))
        execute(c);
      else
        flow.step(pc);
    } catch (const UserError& e) {
      if (!keep_going) throw;
      report(e.diagnostics);
      ok = false;
    }
  }
  return ok;
}

}  // namespace clyde::interp
