// The expression grammar, one rule per precedence level (lowest first), and
// parse_expression. This is the one translation unit that instantiates it;
// the statement and command grammars call it through expression_parser.
#include "lang/parse.hpp"
#include "lang/x3_parsers.hpp"

namespace clyde::detail {

namespace {

using ast::BinaryOp;

struct rel_ops_table : x3::symbols<BinaryOp> {
  rel_ops_table() {
    add("<", BinaryOp::Lt)("<=", BinaryOp::Le)(">", BinaryOp::Gt)(">=", BinaryOp::Ge)(
        "==", BinaryOp::Eq)("<>", BinaryOp::Ne);
  }
} const rel_ops;

struct add_ops_table : x3::symbols<BinaryOp> {
  add_ops_table() { add("+", BinaryOp::Add)("-", BinaryOp::Sub); }
} const add_ops;

// Rule names are what "expected ..." messages say. Rules whose attribute
// carries a place record it (annotate_position); chain, prefix and parens
// set theirs themselves.
struct expression_id;
struct or_expr_id;
struct and_expr_id;
struct not_expr_id;
struct relation_id;
struct additive_id;
struct multiplicative_id;
struct unary_id;
struct power_id;
struct exponent_id;
struct primary_id;
struct number_id : annotate_position {};
struct name_id : annotate_position {};
struct system_name_id : annotate_position {};
struct ref_id : annotate_position {};
struct subscript_id;
struct call_id : annotate_position {};
struct call_args_id;
struct conditional_id : annotate_position {};
struct conditional_body_id;
struct paren_id;
struct paren_body_id;
struct close_paren_id;
struct close_bracket_id;
struct then_id;
struct else_id;
struct or_op_id;
struct and_op_id;
struct rel_op_id;
struct add_op_id;
struct mul_op_id;
struct pow_op_id;

x3::rule<expression_id, raw::Operand> const expression = "an expression";
x3::rule<or_expr_id, raw::Operand> const or_expr = "an expression";
x3::rule<and_expr_id, raw::Operand> const and_expr = "an expression";
x3::rule<not_expr_id, raw::Operand> const not_expr = "an expression";
x3::rule<relation_id, raw::Operand> const relation = "an expression";
x3::rule<additive_id, raw::Operand> const additive = "an expression";
x3::rule<multiplicative_id, raw::Operand> const multiplicative = "an expression";
x3::rule<unary_id, raw::Operand> const unary = "an expression";
x3::rule<power_id, raw::Operand> const power = "an expression";
x3::rule<exponent_id, raw::Operand> const exponent = "an expression";
x3::rule<primary_id, raw::Operand> const primary = "an expression";
x3::rule<number_id, raw::Number> const number = "a number";
x3::rule<name_id, raw::Name> const name = "a name";
x3::rule<system_name_id, raw::Name> const system_name = "a system name";
x3::rule<ref_id, raw::Ref> const ref = "a name";
x3::rule<subscript_id, raw::Name> const subscript = "a system name";
x3::rule<call_id, raw::Call> const call = "a function call";
x3::rule<call_args_id, std::vector<raw::Operand>> const call_args = "arguments";
x3::rule<conditional_id, raw::Conditional> const conditional = "a conditional";
x3::rule<conditional_body_id, raw::Conditional> const conditional_body = "a conditional";
x3::rule<paren_id, raw::Chain> const paren = "a parenthesized expression";
x3::rule<paren_body_id, raw::Operand> const paren_body = "an expression";
x3::rule<close_paren_id> const close_paren = "')'";
x3::rule<close_bracket_id> const close_bracket = "']'";
x3::rule<then_id> const then_kw = "'THEN'";
x3::rule<else_id> const else_kw = "'ELSE'";
x3::rule<or_op_id, BinaryOp> const or_op = "'OR'";
x3::rule<and_op_id, BinaryOp> const and_op = "'AND'";
x3::rule<rel_op_id, BinaryOp> const rel_op = "a relation";
x3::rule<add_op_id, BinaryOp> const add_op = "'+' or '-'";
x3::rule<mul_op_id, BinaryOp> const mul_op = "'*' or '/'";
x3::rule<pow_op_id, BinaryOp> const pow_op = "'^'";

// One rule per precedence level, lowest first; chain(a, op, b) is
// a >> *(op > b). IF c THEN a ELSE b is a primary (2*IF ...), so it needs no
// level of its own; its ELSE branch is a whole expression, which nests
// ELSE IF.
auto const expression_def = or_expr;
auto const or_expr_def = chain(and_expr, or_op, and_expr);
auto const and_expr_def = chain(not_expr, and_op, not_expr);
auto const not_expr_def = prefix(true, relation);
auto const relation_def = chain(additive, rel_op, additive, /*single=*/true);
auto const additive_def = chain(multiplicative, add_op, multiplicative);
auto const multiplicative_def = chain(unary, mul_op, unary);
auto const unary_def = prefix(false, power);  // -x^2 is -(x^2)
auto const power_def = chain(primary, pow_op, exponent);
auto const exponent_def = prefix(false, primary);  // 2^-1
auto const primary_def = number | conditional | call | ref | paren;

auto const number_def = number_parser{};
auto const name_def = name_parser(false);
auto const system_name_def = name_parser(false);
auto const ref_def = name >> -nested('[', x3::lit('['), subscript);
auto const subscript_def = x3::expect[system_name] > close_bracket;
auto const call_def = name >> nested('(', x3::lit('('), call_args);
auto const call_args_def = -(expression >> *(',' > expression)) > close_paren;
auto const conditional_def = nested('I', kw("if"), conditional_body);
auto const conditional_body_def =
    x3::expect[expression] > then_kw > expression > else_kw > expression;
auto const paren_def = parens(paren_body);
auto const paren_body_def = x3::expect[expression] > close_paren;

auto const close_paren_def = x3::lit(')');
auto const close_bracket_def = x3::lit(']');
auto const then_kw_def = kw("then");
auto const else_kw_def = kw("else");
auto const or_op_def = kw("or") >> x3::attr(BinaryOp::Or);
auto const and_op_def = kw("and") >> x3::attr(BinaryOp::And);
auto const rel_op_def = rel_ops;
auto const add_op_def = add_ops;
auto const mul_op_def = (x3::lexeme[x3::lit('*') >> !x3::lit('*')] >> x3::attr(BinaryOp::Mul)) |
                        (x3::lit('/') >> x3::attr(BinaryOp::Div));
auto const pow_op_def = (x3::lit("**") | x3::lit('^')) >> x3::attr(BinaryOp::Pow);

BOOST_SPIRIT_DEFINE(expression, or_expr, and_expr, not_expr, relation, additive, multiplicative,
                    unary, power, exponent, primary, number, name, system_name, ref, subscript,
                    call, call_args, conditional, conditional_body, paren, paren_body, close_paren,
                    close_bracket, then_kw, else_kw, or_op, and_op, rel_op, add_op, mul_op,
                    pow_op)

}  // namespace

bool parse_raw_expression(const Source& source, It& first, It last, raw::Operand& out) {
  ParseState state;
  It i = first;
  try {
    if (!x3::phrase_parse(i, last, x3::with<state_tag>(state)[expression], skipper, out,
                          x3::skip_flag::dont_post_skip))
      return false;
  } catch (const x3::expectation_failure<It>& e) {
    throw describe_failure(e.which(), e.where(), {source, last, &state.open});
  }
  first = i;
  return true;
}

}  // namespace clyde::detail

namespace clyde {

namespace {

ast::ExprPtr parse_whole_expression(const SourcePtr& source, detail::It first, detail::It last,
                                    Diagnostics& diags) {
  using namespace detail;
  try {
    raw::Operand chain;
    It i = first;
    if (!parse_raw_expression(*source, i, last, chain)) {
      const It at = skip_space(first, last, true);
      const Token t = token_at(at, last);
      if (t.kind == Token::End) throw SyntaxError{at, "expected an expression", 1};
      if (t.kind == Token::Bad) throw SyntaxError{at, unexpected(t), 1};
      if (std::string k = keyword_as_name(t); !k.empty())
        throw SyntaxError{at, k, static_cast<uint32_t>(t.end - t.begin)};
      throw SyntaxError{at, concat("expected an expression, found '", show(t), "'"),
                        static_cast<uint32_t>(t.end - t.begin)};
    }
    const It rest = skip_space(i, last, true);
    if (rest != last) {
      const Token t = token_at(rest, last);
      throw SyntaxError{rest,
                        t.kind == Token::Bad ? unexpected(t)
                                             : concat(unexpected(t), " after the expression"),
                        static_cast<uint32_t>(t.end - t.begin)};
    }
    return Converter(*source).expr(chain);
  } catch (const SyntaxError& e) {
    report(diags, source, e);
    return nullptr;
  }
}

}  // namespace

ast::ExprPtr parse_expression(const SourcePtr& source, uint32_t begin, uint32_t end,
                              Diagnostics& diags) {
  using namespace detail;
  const std::string& text = source->text();
  end = std::min<uint32_t>(end, static_cast<uint32_t>(text.size()));
  begin = std::min(begin, end);
  const It first = text.data() + begin, last = text.data() + end;
  if (!may_nest_deeply(first, last)) return parse_whole_expression(source, first, last, diags);
  ast::ExprPtr e;
  run_on_large_stack([&] { e = parse_whole_expression(source, first, last, diags); });
  return e;
}

}  // namespace clyde
