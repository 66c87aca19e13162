// Expressions: every operator, its precedence and associativity (checked on
// printed trees), literals, names, calls, conditionals, places, and the
// wording of expression errors.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::expr;
using testing::source;
using testing::tree;

struct Case {
  const char* text;
  const char* tree;
};

class Precedence : public ::testing::TestWithParam<Case> {};

TEST_P(Precedence, Tree) { EXPECT_EQ(expr(GetParam().text), GetParam().tree) << GetParam().text; }

INSTANTIATE_TEST_SUITE_P(
    Operators, Precedence,
    ::testing::Values(
        // + - * / left-associative, * above +
        Case{"a+b", "(+ a b)"}, Case{"a-b-c", "(- (- a b) c)"}, Case{"a+b*c", "(+ a (* b c))"},
        Case{"a*b+c", "(+ (* a b) c)"}, Case{"a/b/c", "(/ (/ a b) c)"},
        Case{"a*b/c*d", "(* (/ (* a b) c) d)"}, Case{"a-b+c", "(+ (- a b) c)"},
        // power: right-associative, above unary minus, signed exponent
        Case{"a^b^c", "(^ a (^ b c))"}, Case{"a**b**c", "(^ a (^ b c))"},
        Case{"a^b**c", "(^ a (^ b c))"}, Case{"-x^2", "(- (^ x 2))"},
        Case{"2^-1", "(^ 2 (- 1))"}, Case{"2^-x^2", "(^ 2 (- (^ x 2)))"},
        Case{"2^+x", "(^ 2 (+ x))"}, Case{"a*b^c", "(* a (^ b c))"},
        Case{"(a^b)^c", "(^ (^ a b) c)"}, Case{"a ** 2", "(^ a 2)"},
        // unary
        Case{"-a", "(- a)"}, Case{"+a", "(+ a)"}, Case{"--a", "(- (- a))"},
        Case{"-a*b", "(* (- a) b)"}, Case{"a*-b", "(* a (- b))"}, Case{"a--b", "(- a (- b))"},
        Case{"-a+b", "(+ (- a) b)"},
        // relations below + and above NOT / AND / OR
        Case{"a<b", "(< a b)"}, Case{"a<=b", "(<= a b)"}, Case{"a>b", "(> a b)"},
        Case{"a>=b", "(>= a b)"}, Case{"a==b", "(== a b)"}, Case{"a<>b", "(<> a b)"},
        Case{"a+1 < b*2", "(< (+ a 1) (* b 2))"}, Case{"a < -b", "(< a (- b))"},
        Case{"NOT a < b", "(not (< a b))"}, Case{"not not a", "(not (not a))"},
        Case{"NOT a AND b", "(and (not a) b)"}, Case{"a AND b AND c", "(and (and a b) c)"},
        Case{"a OR b OR c", "(or (or a b) c)"}, Case{"a OR b AND c", "(or a (and b c))"},
        Case{"a AND b OR c", "(or (and a b) c)"},
        Case{"a<b AND c>=d OR NOT e==f", "(or (and (< a b) (>= c d)) (not (== e f)))"},
        // keywords in any case
        Case{"a and b Or c", "(or (and a b) c)"}, Case{"nOt a", "(not a)"},
        // primaries
        Case{"(a)", "a"}, Case{"((a+b))*c", "(* (+ a b) c)"}, Case{"f()", "(f())"},
        Case{"sin(x)", "(sin() x)"}, Case{"atan2(y, x+1)", "(atan2() y (+ x 1))"},
        Case{"max(a, b, c)", "(max() a b c)"}, Case{"f (x)", "(f() x)"},
        Case{"f(g(x))", "(f() (g() x))"}, Case{"y[proc]", "y[proc]"},
        Case{"y[proc]*2", "(* y[proc] 2)"}, Case{"x [ s ]", "x[s]"}, Case{"_a1", "_a1"},
        // conditionals
        Case{"IF a THEN b ELSE c", "(if a b c)"},
        Case{"IF a THEN b ELSE IF c THEN d ELSE e", "(if a b (if c d e))"},
        Case{"if x > 0 then 1 else -1", "(if (> x 0) 1 (- 1))"},
        Case{"2*IF x>0 THEN 1 ELSE -1", "(* 2 (if (> x 0) 1 (- 1)))"},
        Case{"IF a THEN b ELSE c + 1", "(if a b (+ c 1))"},
        Case{"IF IF a THEN b ELSE c THEN d ELSE e", "(if (if a b c) d e)"},
        Case{"IF a AND b THEN x ELSE y", "(if (and a b) x y)"},
        Case{"u = 1", "t.t:1:3: error: unexpected '=' after the expression\n  u = 1\n    ^\n"},
        Case{"IF v < -ulim THEN -ulim ELSE IF v > ulim THEN ulim ELSE v",
             "(if (< v (- ulim)) (- ulim) (if (> v ulim) ulim v))"},
        // blanks, tabs, comments and line ends inside an expression
        Case{" a\t+ b ", "(+ a b)"}, Case{"a + \" note\n b", "(+ a b)"}));

TEST(Numbers, Formats) {
  EXPECT_EQ(expr("1"), "1");
  EXPECT_EQ(expr("1.5"), "1.5");
  EXPECT_EQ(expr(".5"), "0.5");
  EXPECT_EQ(expr("1."), "1");
  EXPECT_EQ(expr("1e-3"), "0.001");
  EXPECT_EQ(expr("2.5E+3"), "2500");
  EXPECT_EQ(expr("1E3"), "1000");
  EXPECT_EQ(expr("1.e2"), "100");
  EXPECT_EQ(expr("007"), "7");
  EXPECT_EQ(expr("9.801"), "9.801");
  EXPECT_EQ(expr("1e308"), "1e+308");
  EXPECT_EQ(expr("0e999"), "0");
  EXPECT_EQ(expr("2.3e-308"), "2.3e-308");
}

TEST(Numbers, Errors) {
  EXPECT_EQ(expr("1e999"), "t.t:1:1: error: number out of range\n  1e999\n  ^~~~~\n");
  EXPECT_EQ(expr("x + 123456789e400"),
            "t.t:1:5: error: number out of range\n  x + 123456789e400\n      ^~~~~~~~~~~~~\n");
  // Too small to represent is an error, not a silent zero.
  EXPECT_EQ(expr("1e-400"),
            "t.t:1:1: error: number too small to represent (below 2.2e-308, the smallest normal "
            "double); write 0 for zero\n  1e-400\n  ^~~~~~\n");
  EXPECT_EQ(expr("2x"), "t.t:1:1: error: malformed number '2x'\n  2x\n  ^~\n");
  EXPECT_EQ(expr("1.5.3"), "t.t:1:1: error: malformed number '1.5.3'\n  1.5.3\n  ^~~~~\n");
  EXPECT_EQ(expr("1e"), "t.t:1:1: error: malformed number '1e'\n  1e\n  ^~\n");
}

TEST(Names, KeepSpellingAndKey) {
  auto src = source("ThetaDot1 + x[MQValue]");
  Diagnostics d;
  auto e = parse_expression(src, 0, 22, d);
  ASSERT_TRUE(e) << testing::printed(d);
  const auto& b = std::get<ast::Binary>(e->node);
  const auto& lhs = std::get<ast::Ref>(b.lhs->node);
  EXPECT_EQ(lhs.name.text, "ThetaDot1");
  EXPECT_EQ(lhs.name.key, "thetadot1");
  EXPECT_EQ(lhs.name.offset, 0u);
  const auto& rhs = std::get<ast::Ref>(b.rhs->node);
  EXPECT_EQ(rhs.name.text, "x");
  ASSERT_TRUE(rhs.system);
  EXPECT_EQ(rhs.system->text, "MQValue");
  EXPECT_EQ(rhs.system->key, "mqvalue");
  EXPECT_EQ(rhs.system->offset, 14u);
}

TEST(Places, EveryNodeHasItsRange) {
  //                 0123456789012345678901234567
  const std::string t = "(a + b)*f(c, -d) + IF p THEN 1 ELSE x^2";
  auto src = source(t);
  Diagnostics d;
  auto e = parse_expression(src, 0, static_cast<uint32_t>(t.size()), d);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->offset, 0u);
  EXPECT_EQ(e->end, t.size());
  const auto& sum = std::get<ast::Binary>(e->node);
  const auto& prod = std::get<ast::Binary>(sum.lhs->node);
  EXPECT_EQ(prod.lhs->offset, 0u);  // the parentheses belong to the sum inside
  EXPECT_EQ(prod.lhs->end, 7u);
  EXPECT_EQ(prod.rhs->offset, 8u);  // f(c, -d)
  EXPECT_EQ(prod.rhs->end, 16u);
  const auto& call = std::get<ast::Call>(prod.rhs->node);
  EXPECT_EQ(call.function.offset, 8u);
  ASSERT_EQ(call.args.size(), 2u);
  EXPECT_EQ(call.args[1]->offset, 13u);
  EXPECT_EQ(call.args[1]->end, 15u);
  EXPECT_EQ(sum.rhs->offset, 19u);  // the IF
  EXPECT_EQ(sum.rhs->end, t.size());
  const auto& cond = std::get<ast::Conditional>(sum.rhs->node);
  EXPECT_EQ(cond.else_value->offset, 36u);
  EXPECT_EQ(cond.else_value->end, 39u);
}

TEST(Places, RangeInsideALargerSource) {
  const std::string t = "simu 0 2*pi";
  auto src = source(t);
  Diagnostics d;
  auto e = parse_expression(src, 7, 11, d);
  ASSERT_TRUE(e);
  EXPECT_EQ(tree(*e), "(* 2 pi)");
  EXPECT_EQ(e->offset, 7u);
  EXPECT_EQ(e->end, 11u);
  auto m = parse_expression(source("-1.55"), 0, 5, d);
  ASSERT_TRUE(m);
  EXPECT_EQ(tree(*m), "(- 1.55)");
  EXPECT_TRUE(d.empty());
}

// The whole printed diagnostic: place, message, source line, caret.
TEST(ExpressionErrors, Pinned) {
  EXPECT_EQ(expr("a<b<c"), "t.t:1:4: error: relations do not chain; use AND\n  a<b<c\n     ^\n");
  EXPECT_EQ(expr("a == b <> c"),
            "t.t:1:8: error: relations do not chain; use AND\n  a == b <> c\n         ^~\n");
  EXPECT_EQ(expr("(a+b"),
            "t.t:1:5: error: expected ')' to close '(' at column 1\n  (a+b\n      ^\n");
  EXPECT_EQ(expr("x*(a b)"),
            "t.t:1:6: error: expected ')' to close '(' at column 3\n  x*(a b)\n       ^\n");
  EXPECT_EQ(expr("f(a b)"),
            "t.t:1:5: error: expected ')' to close '(' at column 2\n  f(a b)\n      ^\n");
  EXPECT_EQ(expr("f(a,)"), "t.t:1:5: error: expected an expression after ','\n  f(a,)\n      ^\n");
  EXPECT_EQ(expr("a +"), "t.t:1:4: error: expected an expression after '+'\n  a +\n     ^\n");
  EXPECT_EQ(expr("a + )"), "t.t:1:5: error: expected an expression after '+'\n  a + )\n      ^\n");
  EXPECT_EQ(expr("a ** "), "t.t:1:5: error: expected an expression after '**'\n  a ** \n      ^\n");
  EXPECT_EQ(expr("a * * b"),
            "t.t:1:5: error: expected an expression after '*'\n  a * * b\n      ^\n");
  EXPECT_EQ(expr("-"), "t.t:1:2: error: expected an expression after '-'\n  -\n   ^\n");
  EXPECT_EQ(expr("NOT"), "t.t:1:4: error: expected an expression after 'NOT'\n  NOT\n     ^\n");
  EXPECT_EQ(expr("a AND"),
            "t.t:1:6: error: expected an expression after 'AND'\n  a AND\n       ^\n");
  EXPECT_EQ(expr("x["), "t.t:1:3: error: expected a system name after '['\n  x[\n    ^\n");
  EXPECT_EQ(expr("x[s"), "t.t:1:4: error: expected ']' to close '[' at column 2\n  x[s\n     ^\n");
  EXPECT_EQ(expr("IF a b"),
            "t.t:1:6: error: expected 'THEN' after the condition of 'IF' at column 1\n"
            "  IF a b\n       ^\n");
  EXPECT_EQ(expr("1 + IF a THEN b"),
            "t.t:1:16: error: expected 'ELSE' to complete 'IF' at column 5 (every IF needs an "
            "ELSE)\n  1 + IF a THEN b\n                 ^\n");
  EXPECT_EQ(expr("IF THEN"),
            "t.t:1:4: error: expected an expression after 'IF'\n  IF THEN\n     ^~~~\n");
  EXPECT_EQ(expr("a b"), "t.t:1:3: error: unexpected 'b' after the expression\n  a b\n    ^\n");
  EXPECT_EQ(expr("f(x) (y)"),
            "t.t:1:6: error: unexpected '(' after the expression\n  f(x) (y)\n       ^\n");
  EXPECT_EQ(expr(""), "t.t:1:1: error: expected an expression\n  \n  ^\n");
  EXPECT_EQ(expr(")"), "t.t:1:1: error: expected an expression, found ')'\n  )\n  ^\n");
  EXPECT_EQ(expr("new"),
            "t.t:1:1: error: 'new' is a keyword and cannot name a variable\n  new\n  ^~~\n");
  EXPECT_EQ(
      expr("x + Time"),
      "t.t:1:5: error: 'Time' is a keyword and cannot name a variable\n  x + Time\n      ^~~~\n");
  EXPECT_EQ(expr("sin(state)"),
            "t.t:1:5: error: 'state' is a keyword and cannot name a variable\n  sin(state)\n      "
            "^~~~~\n");
  EXPECT_EQ(expr("x[end]"),
            "t.t:1:3: error: 'end' is a keyword and cannot name a system\n  x[end]\n    ^~~\n");
  EXPECT_EQ(expr("a + then"),
            "t.t:1:5: error: expected an expression after '+'\n  a + then\n      ^~~~\n");
}

TEST(ExpressionErrors, ParenthesisOpenedOnAnotherLine) {
  EXPECT_EQ(expr("(a +\n b"),
            "t.t:2:3: error: expected ')' to close '(' at line 1, column 1\n   b\n    ^\n");
}

TEST(ExpressionErrors, BadBytes) {
  EXPECT_EQ(expr(std::string("a + \x01")),
            "t.t:1:5: error: unexpected character '\\x01'\n  a +  \n      ^\n");
  EXPECT_EQ(expr("a \xce\xb8"),
            "t.t:1:3: error: unexpected character '\\xce'\n  a \xce\xb8\n    ^\n");
  EXPECT_EQ(expr(std::string("\x7f", 1)),
            "t.t:1:1: error: unexpected character '\\x7f'\n   \n  ^\n");
  EXPECT_EQ(expr(std::string("x\0y", 3)),
            "t.t:1:2: error: unexpected character '\\x00'\n  x y\n   ^\n");
}

}  // namespace
}  // namespace clyde
