#include "lang/x3_ast.hpp"

#include <algorithm>
#include <charconv>

namespace clyde::detail {

namespace x3 = boost::spirit::x3;

namespace {

// Whether an out-of-range literal is too large (an error) rather than too
// small (it becomes 0): the decimal exponent of its first significant digit.
bool overflows(It p, It end) {
  long exponent = 0;
  bool seen = false;
  int before_point = 0, leading_zeros = 0;
  bool point = false;
  for (; p != end && (is_digit(*p) || *p == '.'); ++p) {
    if (*p == '.') {
      point = true;
    } else if (!seen && *p == '0') {
      if (point) ++leading_zeros;
    } else {
      seen = true;
      if (!point) ++before_point;
    }
  }
  if (p != end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative = false;
    if (p != end && (*p == '+' || *p == '-')) negative = *p++ == '-';
    for (; p != end && is_digit(*p); ++p) exponent = std::min(exponent * 10 + (*p - '0'), 1000000L);
    if (negative) exponent = -exponent;
  }
  const long magnitude =
      before_point > 0 ? before_point - 1 + exponent : exponent - leading_zeros - 1;
  return magnitude > 0;
}

}  // namespace

ast::Name Converter::name(const raw::Name& n) const {
  return ast::make_name(std::string(n.begin, n.end), offset(n.begin));
}

ast::Ref Converter::ref(const raw::Ref& r) const {
  ast::Ref out;
  out.name = name(r.name);
  if (r.system) out.system = name(*r.system);
  return out;
}

ast::ExprPtr Converter::expr(const raw::Operand& o) { return operand(o).expr; }

Converter::Built Converter::number(const raw::Number& n) const {
  double value = 0;
  const auto [ptr, ec] = std::from_chars(n.begin, n.end, value);
  const auto length = static_cast<uint32_t>(n.end - n.begin);
  if (ec == std::errc::result_out_of_range) {
    if (overflows(n.begin, n.end)) throw SyntaxError{n.begin, "number out of range", length};
    // Not silently zero: a value typed as 1e-400 was meant to be something.
    throw SyntaxError{n.begin,
                      "number too small to represent (below 2.2e-308, the smallest normal "
                      "double); write 0 for zero",
                      length};
  } else if (ec != std::errc() || ptr != n.end) {
    throw SyntaxError{
        n.begin, concat("malformed number '", show({Token::Number, n.begin, n.end}), "'"), length};
  }
  auto e = std::make_unique<ast::Expr>();
  e->offset = offset(n.begin);
  e->end = offset(n.end);
  e->node = ast::Number{value};
  return {std::move(e), 0};
}

Converter::Built Converter::binary(ast::BinaryOp op, Built lhs, Built rhs, It chain_begin) const {
  const int depth = std::max(lhs.depth, rhs.depth) + 1;
  if (depth > kMaxTreeDepth)
    throw SyntaxError{chain_begin,
                      concat("expression too long (more than ", std::to_string(kMaxTreeDepth),
                             " operations in a chain)"),
                      1};
  auto e = std::make_unique<ast::Expr>();
  e->offset = lhs.expr->offset;
  e->end = rhs.expr->end;
  e->node = ast::Binary{op, std::move(lhs.expr), std::move(rhs.expr)};
  return {std::move(e), depth};
}

Converter::Built Converter::apply_prefix(const raw::Prefix& p, Built operand) {
  for (auto it = p.ops.rbegin(); it != p.ops.rend(); ++it) {
    auto e = std::make_unique<ast::Expr>();
    e->offset = offset(it->second);
    e->end = operand.expr->end;
    e->node = ast::Unary{it->first, std::move(operand.expr)};
    operand = {std::move(e), operand.depth + 1};
    if (operand.depth > kMaxTreeDepth)
      throw SyntaxError{it->second,
                        concat("expression too long (more than ", std::to_string(kMaxTreeDepth),
                               " operations in a chain)"),
                        1};
  }
  return operand;
}

struct Converter::Visit {
  using result_type = Built;
  Converter& c;

  Built operator()(const raw::Number& n) const { return c.number(n); }
  Built operator()(const raw::Ref& r) const {
    auto e = std::make_unique<ast::Expr>();
    e->offset = c.offset(r.begin);
    e->end = c.offset(r.end);
    e->node = c.ref(r);
    return {std::move(e), 0};
  }
  Built operator()(const x3::forward_ast<raw::Call>& f) const {
    const raw::Call& call = f.get();
    ast::Call out;
    out.function = c.name(call.function);
    int depth = 0;
    for (const raw::Operand& a : call.args) {
      Built b = c.operand(a);
      depth = std::max(depth, b.depth);
      out.args.push_back(std::move(b.expr));
    }
    auto e = std::make_unique<ast::Expr>();
    e->offset = c.offset(call.begin);
    e->end = c.offset(call.end);
    e->node = std::move(out);
    return {std::move(e), depth + 1};
  }
  Built operator()(const x3::forward_ast<raw::Conditional>& f) const {
    const raw::Conditional& cond = f.get();
    Built a = c.operand(cond.condition), b = c.operand(cond.then_value),
          d = c.operand(cond.else_value);
    const int depth = std::max({a.depth, b.depth, d.depth}) + 1;
    auto e = std::make_unique<ast::Expr>();
    e->offset = c.offset(cond.begin);
    e->end = c.offset(cond.end);
    e->node = ast::Conditional{std::move(a.expr), std::move(b.expr), std::move(d.expr)};
    return {std::move(e), depth};
  }
  Built operator()(const x3::forward_ast<raw::Chain>& f) const { return c.chain(f.get()); }
  Built operator()(const x3::forward_ast<raw::Prefix>& f) const {
    const raw::Prefix& p = f.get();
    return c.apply_prefix(p, c.operand(p.operand));
  }
};

Converter::Built Converter::operand(const raw::Operand& o) {
  return o.apply_visitor(Visit{*this});
}

Converter::Built Converter::chain(const raw::Chain& c) {
  Built acc;
  if (!c.rest.empty() && c.rest.front().op == ast::BinaryOp::Pow) {
    acc = power(c);
  } else {
    acc = operand(c.first);
    for (const raw::Operation& op : c.rest)
      acc = binary(op.op, std::move(acc), operand(op.operand), c.begin);
  }
  // A parenthesized expression spans its parentheses.
  if (c.begin) {
    acc.expr->offset = offset(c.begin);
    acc.expr->end = offset(c.end);
  }
  return acc;
}

// a ^ b ^ c is a ^ (b ^ c); a sign before an exponent covers the rest of the
// chain: 2 ^ -x ^ 2 is 2 ^ (-(x ^ 2)).
Converter::Built Converter::power(const raw::Chain& c) {
  Built acc;
  for (auto it = c.rest.rbegin(); it != c.rest.rend(); ++it) {
    const auto* p = boost::get<x3::forward_ast<raw::Prefix>>(&it->operand.get());
    Built base = operand(p ? p->get().operand : it->operand);
    Built cur = acc.expr ? binary(ast::BinaryOp::Pow, std::move(base), std::move(acc), c.begin)
                         : std::move(base);
    acc = p ? apply_prefix(p->get(), std::move(cur)) : std::move(cur);
  }
  return binary(ast::BinaryOp::Pow, operand(c.first), std::move(acc), c.begin);
}

}  // namespace clyde::detail
