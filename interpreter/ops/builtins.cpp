#include "interpreter/ops/builtins.hpp"

#include <numbers>

namespace clyde::interp {

namespace {

// A function of as many arguments as its operation has operands.
constexpr Builtin fixed(std::string_view name, Op op) {
  return {name, op, op_operands(op), op_operands(op)};
}
// min and max fold any number of arguments, two at a time.
constexpr Builtin folded(std::string_view name, Op op) { return {name, op, op_operands(op), -1}; }

}  // namespace

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> table = {
      fixed("sin", Op::Sin),     fixed("cos", Op::Cos),     fixed("tan", Op::Tan),
      fixed("asin", Op::Asin),   fixed("acos", Op::Acos),   fixed("atan", Op::Atan),
      fixed("atan2", Op::Atan2), fixed("sinh", Op::Sinh),   fixed("cosh", Op::Cosh),
      fixed("tanh", Op::Tanh),   fixed("exp", Op::Exp),     fixed("ln", Op::Log),
      fixed("log", Op::Log),     fixed("log10", Op::Log10), fixed("sqrt", Op::Sqrt),
      fixed("abs", Op::Abs),     fixed("sign", Op::Sign),   folded("min", Op::Min),
      folded("max", Op::Max),    fixed("mod", Op::Mod),     fixed("floor", Op::Floor),
  };
  return table;
}

const Builtin* find_builtin(std::string_view lower_name) {
  for (const Builtin& b : builtins())
    if (b.name == lower_name) return &b;
  return nullptr;
}

Op unary_op(ast::UnaryOp op) {
  switch (op) {
    case ast::UnaryOp::Plus: return Op::Copy;
    case ast::UnaryOp::Minus: return Op::Neg;
    case ast::UnaryOp::Not: return Op::Not;
  }
  return Op::Count;
}

Op binary_op(ast::BinaryOp op) {
  switch (op) {
    case ast::BinaryOp::Add: return Op::Add;
    case ast::BinaryOp::Sub: return Op::Sub;
    case ast::BinaryOp::Mul: return Op::Mul;
    case ast::BinaryOp::Div: return Op::Div;
    case ast::BinaryOp::Pow: return Op::Pow;
    case ast::BinaryOp::Lt: return Op::Lt;
    case ast::BinaryOp::Le: return Op::Le;
    case ast::BinaryOp::Gt: return Op::Gt;
    case ast::BinaryOp::Ge: return Op::Ge;
    case ast::BinaryOp::Eq: return Op::Eq;
    case ast::BinaryOp::Ne: return Op::Ne;
    case ast::BinaryOp::And: return Op::And;
    case ast::BinaryOp::Or: return Op::Or;
  }
  return Op::Count;
}

std::optional<double> builtin_constant(std::string_view lower_name) {
  if (lower_name == "pi") return std::numbers::pi;
  return std::nullopt;
}

}  // namespace clyde::interp
