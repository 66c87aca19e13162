#include "interpreter/ops/const_eval.hpp"

#include "interpreter/ops/builtins.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {
namespace {

struct Evaluator {
  const SourcePtr& source;
  const NameLookup& lookup;
  Diagnostics& diags;

  std::optional<double> eval(const ast::Expr& e) {
    return std::visit([&](const auto& n) { return eval_node(e, n); }, e.node);
  }
  std::optional<double> eval_node(const ast::Expr&, const ast::Number& n) { return n.value; }
  std::optional<double> eval_node(const ast::Expr&, const ast::Ref& r) {
    if (!r.system)
      if (auto c = builtin_constant(r.name.key)) return c;
    return lookup(r, diags);
  }
  std::optional<double> eval_node(const ast::Expr&, const ast::Unary& u) {
    auto v = eval(*u.operand);
    if (!v) return v;
    return apply(unary_op(u.op), *v);
  }
  std::optional<double> eval_node(const ast::Expr&, const ast::Binary& b) {
    auto l = eval(*b.lhs);
    auto r = eval(*b.rhs);
    if (!l || !r) return std::nullopt;
    return apply(binary_op(b.op), *l, *r);
  }
  std::optional<double> eval_node(const ast::Expr& e, const ast::Call& c) {
    const Builtin* f = find_builtin(c.function.key);
    const int n = static_cast<int>(c.args.size());
    if (!f) {
      diags.error(source, c.function.offset,
                  "unknown function '" + c.function.text + "'", c.function.length());
      return std::nullopt;
    }
    if (n < f->min_args || (f->max_args >= 0 && n > f->max_args)) {
      diags.error(source, e.offset, "wrong number of arguments to '" + c.function.text + "'",
                  c.function.length());
      return std::nullopt;
    }
    std::vector<double> args;
    for (const auto& a : c.args) {
      auto v = eval(*a);
      if (!v) return std::nullopt;
      args.push_back(*v);
    }
    double acc = apply(f->op, args[0], n > 1 ? args[1] : 0.0);
    for (int i = 2; i < n; ++i) acc = apply(f->op, acc, args[i]);
    return acc;
  }
  std::optional<double> eval_node(const ast::Expr&, const ast::Conditional& c) {
    auto cond = eval(*c.condition);
    if (!cond) return std::nullopt;
    return *cond != 0 ? eval(*c.then_value) : eval(*c.else_value);
  }
};

}  // namespace

std::optional<double> evaluate_constant(const ast::Expr& expr, const SourcePtr& source,
                                        const NameLookup& lookup, Diagnostics& diags) {
  Evaluator ev{source, lookup, diags};
  return ev.eval(expr);
}

namespace {

// The operands of a node, in order (only the branch taken of a conditional).
std::vector<const ast::Expr*> operands(const ast::Expr& e, Evaluator& ev) {
  std::vector<const ast::Expr*> out;
  if (const auto* u = std::get_if<ast::Unary>(&e.node)) out.push_back(u->operand.get());
  if (const auto* b = std::get_if<ast::Binary>(&e.node)) out = {b->lhs.get(), b->rhs.get()};
  if (const auto* c = std::get_if<ast::Call>(&e.node))
    for (const auto& a : c->args) out.push_back(a.get());
  if (const auto* c = std::get_if<ast::Conditional>(&e.node)) {
    const auto cond = ev.eval(*c->condition);
    out.push_back(c->condition.get());
    if (cond && std::isfinite(*cond)) out.push_back(*cond != 0 ? c->then_value.get() : c->else_value.get());
  }
  return out;
}

// As written, without parentheses around the whole.
std::string text_of(const ast::Expr& e, const SourcePtr& source) {
  std::string t = source->text().substr(e.offset, e.end - e.offset);
  while (t.size() > 2 && t.front() == '(' && t.back() == ')') {
    int depth = 0;
    bool whole = true;
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      depth += t[i] == '(' ? 1 : t[i] == ')' ? -1 : 0;
      if (depth == 0) whole = false;
    }
    if (!whole) break;
    t = t.substr(1, t.size() - 2);
  }
  return t;
}


std::string explain(const ast::Expr& e, const SourcePtr& source, Evaluator& ev) {
  const auto value = ev.eval(e);
  if (!value || std::isfinite(*value) || std::holds_alternative<ast::Ref>(e.node)) return "";
  std::string given;
  for (const ast::Expr* o : operands(e, ev)) {
    const auto v = ev.eval(*o);
    if (v && !std::isfinite(*v)) return explain(*o, source, ev);
    if (v && !std::holds_alternative<ast::Number>(o->node))
      given += (given.empty() ? " for " : ", ") + text_of(*o, source) + " = " + format_number(*v, kMessageDigits);
  }
  return text_of(e, source) + " = " + format_number(*value, kMessageDigits) + given;
}

}  // namespace

std::string non_finite_part(const ast::Expr& expr, const SourcePtr& source, const NameLookup& lookup) {
  Diagnostics ignored;
  Evaluator ev{source, lookup, ignored};
  return explain(expr, source, ev);
}

NameLookup constants_only(const SourcePtr& source, std::string hint) {
  return [source, hint](const ast::Ref& r, Diagnostics& diags) -> std::optional<double> {
    diags.error(source, r.name.offset, "'" + r.name.text + "' is not a constant" + hint,
                r.name.length());
    return std::nullopt;
  };
}

}  // namespace clyde::interp
