#include "interpreter/ops/builtins.hpp"

#include <numbers>

namespace clyde::interp {

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> table = {
      {"sin", Op::Sin, 1, 1},     {"cos", Op::Cos, 1, 1},
      {"tan", Op::Tan, 1, 1},     {"asin", Op::Asin, 1, 1},
      {"acos", Op::Acos, 1, 1},   {"atan", Op::Atan, 1, 1},
      {"atan2", Op::Atan2, 2, 2}, {"sinh", Op::Sinh, 1, 1},
      {"cosh", Op::Cosh, 1, 1},   {"tanh", Op::Tanh, 1, 1},
      {"exp", Op::Exp, 1, 1},     {"ln", Op::Log, 1, 1},
      {"log", Op::Log, 1, 1},     {"log10", Op::Log10, 1, 1},
      {"sqrt", Op::Sqrt, 1, 1},   {"abs", Op::Abs, 1, 1},
      {"sign", Op::Sign, 1, 1},   {"min", Op::Min, 2, -1},
      {"max", Op::Max, 2, -1},    {"mod", Op::Mod, 2, 2},
      {"floor", Op::Floor, 1, 1},
  };
  return table;
}

const Builtin* find_builtin(std::string_view lower_name) {
  for (const Builtin& b : builtins())
    if (b.name == lower_name) return &b;
  return nullptr;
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
