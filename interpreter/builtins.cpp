#include "interpreter/builtins.hpp"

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

std::optional<double> builtin_constant(std::string_view lower_name) {
  if (lower_name == "pi") return std::numbers::pi;
  return std::nullopt;
}

}  // namespace clyde::interp
