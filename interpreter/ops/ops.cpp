#include "interpreter/ops/ops.hpp"

#include <array>

namespace clyde::interp {

std::string_view op_name(Op op) {
  static constexpr std::array<std::string_view, static_cast<size_t>(Op::Count)> names = {
      "copy", "add", "sub", "mul", "div", "neg", "pow", "square", "cube",
      "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh",
      "exp", "log", "log10", "sqrt", "abs", "sign", "floor",
      "atan2", "min", "max", "mod",
      "lt", "le", "gt", "ge", "eq", "ne", "and", "or", "not",
      "select", "sincos", "muladd", "mulsub", "submul",
      "lt.m", "le.m", "gt.m", "ge.m", "eq.m", "ne.m", "abs.m", "sign.m",
      "min.m", "max.m", "floor.m", "call"};
  const auto i = static_cast<size_t>(op);
  return i < names.size() ? names[i] : "?";
}

Op locked_variant(Op op) {
  switch (op) {
    case Op::Lt: return Op::LtM;
    case Op::Le: return Op::LeM;
    case Op::Gt: return Op::GtM;
    case Op::Ge: return Op::GeM;
    case Op::Eq: return Op::EqM;
    case Op::Ne: return Op::NeM;
    case Op::Abs: return Op::AbsM;
    case Op::Sign: return Op::SignM;
    case Op::Min: return Op::MinM;
    case Op::Max: return Op::MaxM;
    case Op::Floor: return Op::FloorM;
    default: return Op::Count;
  }
}

bool is_locked(Op op) { return op >= Op::LtM && op <= Op::FloorM; }

}  // namespace clyde::interp
