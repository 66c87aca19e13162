// The expression grammar of an arm table's columns (dh_table.hpp), once for
// both tables: the numeric one evaluates to doubles, the symbolic one
// (symbolic/symbolic_table.hpp) builds exact GiNaC expressions. The grammar,
// the parentheses and the error positions and messages live here; what a
// number, a name or a call is, and what dividing checks, the caller's Leaves
// say. Header-only and free of GiNaC, so the symbolic room alone includes it.
#pragma once

#include <cstddef>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace clyde::blocks::arm::table {

// Recursive descent, one function per precedence level:
//   sum     = product {('+' | '-') product}
//   product = unary {('*' | '/') unary}
//   unary   = ('-' | '+') unary | power
//   power   = primary ['^' unary]        (so -2^2 = -4, 2^3^2 = 2^9)
//   primary = '(' sum ')' | leaf
// A leaf (a number, pi, a name, a call) is the Leaves' to read.
//
// Leaves provides, for a parser p of type Expression<Value, Leaves>:
//   static constexpr const char* kExpected;     what a leaf is: "a number"
//   static constexpr bool kSpacingHint;         hint at spaces inside a value
//   std::optional<Value> leaf(p);               reads a leaf at p.pos (not at
//       the end, not at '('); nullopt without p.fail() means "no leaf here"
//   Value power(const Value&, const Value&);
//   const char* division_error(const Value& divisor);  nullptr when fine
// The first failure sticks: its message and offset are the result.
template <class Value, class Leaves>
class Expression {
 public:
  // subject is put after the noun of a message, as " for 'alpha'" (or "").
  Expression(std::string_view text, Leaves& leaves, std::string subject = "")
      : s_(text), leaves_(leaves), subject_(std::move(subject)) {}

  // The value, or nullopt with error() and error_offset() set.
  std::optional<Value> run() {
    Value x = sum();
    if (!failed_ && pos < s_.size())
      fail("expected an operator (+ - * / ^) or the end of the value" + subject_ + ", found '" +
           rest() + "'");
    if (failed_) return std::nullopt;
    return x;
  }
  const std::string& error() const { return error_; }
  std::size_t error_offset() const { return error_offset_; }

  // --- for the leaves ---
  std::string_view text() const { return s_; }
  const std::string& subject() const { return subject_; }
  std::size_t pos = 0;
  bool at(char ch) const { return pos < s_.size() && s_[pos] == ch; }
  bool failed() const { return failed_; }
  std::string rest() const { return std::string(s_.substr(pos)); }
  void fail(std::string message) {
    if (failed_) return;
    failed_ = true;
    error_ = std::move(message);
    error_offset_ = pos;
  }

  Value sum() {
    Value x = product();
    while (!failed_ && (at('+') || at('-'))) {
      const char op = s_[pos++];
      const Value y = product();
      x = op == '+' ? x + y : x - y;
    }
    return x;
  }

 private:
  Value product() {
    Value x = unary();
    while (!failed_ && (at('*') || at('/'))) {
      const char op = s_[pos++];
      const std::size_t divisor = pos;
      const Value y = unary();
      if (op == '*') {
        x = x * y;
      } else if (const char* problem = failed_ ? nullptr : leaves_.division_error(y)) {
        pos = divisor;
        fail(problem);
      } else if (!failed_) {
        x = x / y;
      }
    }
    return x;
  }

  Value unary() {
    if (at('-')) {
      ++pos;
      return -unary();
    }
    if (at('+')) {
      ++pos;
      return unary();
    }
    return power();
  }

  Value power() {
    const Value x = primary();
    if (!failed_ && at('^')) {
      ++pos;
      return leaves_.power(x, unary());
    }
    return x;
  }

  Value primary() {
    if (failed_) return Value(0);
    if (pos >= s_.size()) {
      fail("expected " + std::string(Leaves::kExpected) + subject_ + ", found the end of '" +
           std::string(s_) + "'" + spacing_hint());
      return Value(0);
    }
    if (at('(')) {
      const std::size_t open = pos++;
      const Value x = sum();
      if (failed_) return Value(0);
      if (!at(')')) {
        fail("expected ')' to close the '(' at offset " + std::to_string(open + 1) + " of '" +
             std::string(s_) + "', found " + (pos < s_.size() ? "'" + rest() + "'" : "its end"));
        return Value(0);
      }
      ++pos;
      return x;
    }
    if (std::optional<Value> x = leaves_.leaf(*this)) return *x;
    fail("expected " + std::string(Leaves::kExpected) + subject_ + ", found '" + rest() + "'" +
         spacing_hint());
    return Value(0);
  }

  // A column that is a lone operator is an expression written with spaces.
  std::string spacing_hint() const {
    if (Leaves::kSpacingHint && s_.size() == 1 && std::strchr("+-*/^()", s_[0]))
      return " (write an expression without spaces, as -0.5*0.3)";
    return "";
  }

  std::string_view s_;
  Leaves& leaves_;
  std::string subject_;
  bool failed_ = false;
  std::string error_;
  std::size_t error_offset_ = 0;
};

}  // namespace clyde::blocks::arm::table
