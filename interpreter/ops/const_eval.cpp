#include "interpreter/ops/const_eval.hpp"

#include "interpreter/ops/builtins.hpp"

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

NameLookup constants_only(const SourcePtr& source, std::string hint) {
  return [source, hint](const ast::Ref& r, Diagnostics& diags) -> std::optional<double> {
    diags.error(source, r.name.offset, "'" + r.name.text + "' is not a constant" + hint,
                r.name.length());
    return std::nullopt;
  };
}

}  // namespace clyde::interp
