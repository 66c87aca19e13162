// The operations of the evaluation tape and their scalar meaning, shared by
// the tape interpreter and the constant evaluator so both agree bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace clyde::interp {

enum class Op : uint8_t {
  // dst = a
  Copy,
  // arithmetic
  Add, Sub, Mul, Div, Neg, Pow, Square, Cube,
  // functions of one argument
  Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Exp, Log, Log10, Sqrt,
  Abs, Sign, Floor,
  // functions of two arguments
  Atan2, Min, Max, Mod,
  // relations and logic: 1 for true, 0 for false; any non-zero is true
  Lt, Le, Gt, Ge, Eq, Ne, And, Or, Not,
  // dst = a != 0 ? b : c
  Select,
  // dst = sin(a), c = cos(a): one call where a tape needs both
  SinCos,
  // Fused pairs (two roundings, as unfused): dst = a*b + c, a*b - c, c - a*b
  MulAdd, MulSub, SubMul,
  // Discontinuous operations whose branch is locked between solver events
  // (mode index in c, see Tape): the solver locates where they switch by
  // root finding instead of stepping over the switch.
  LtM, LeM, GtM, GeM, EqM, NeM, AbsM, SignM, MinM, MaxM, FloorM,
  // run native block call c (Tape::calls)
  Call,
  Count
};

std::string_view op_name(Op op);

inline double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
// mod(a, b) = a - b floor(a/b): the result takes b's sign; mod(a, 0) = a.
inline double mod_of(double a, double b) { return b == 0 ? a : a - b * std::floor(a / b); }
inline double truth(bool b) { return b ? 1.0 : 0.0; }

// The plain (unlocked) value of an operation of one or two operands.
inline double apply(Op op, double a, double b = 0) {
  switch (op) {
    case Op::Copy: return a;
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Neg: return -a;
    case Op::Pow: return std::pow(a, b);
    case Op::Square: return a * a;
    case Op::Cube: return a * a * a;
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Log10: return std::log10(a);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Abs: case Op::AbsM: return std::fabs(a);
    case Op::Sign: case Op::SignM: return sign_of(a);
    case Op::Floor: case Op::FloorM: return std::floor(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Min: case Op::MinM: return std::fmin(a, b);
    case Op::Max: case Op::MaxM: return std::fmax(a, b);
    case Op::Mod: return mod_of(a, b);
    case Op::Lt: case Op::LtM: return truth(a < b);
    case Op::Le: case Op::LeM: return truth(a <= b);
    case Op::Gt: case Op::GtM: return truth(a > b);
    case Op::Ge: case Op::GeM: return truth(a >= b);
    case Op::Eq: case Op::EqM: return truth(a == b);
    case Op::Ne: case Op::NeM: return truth(a != b);
    case Op::And: return truth(a != 0 && b != 0);
    case Op::Or: return truth(a != 0 || b != 0);
    case Op::Not: return truth(a == 0);
    default: return std::nan("");
  }
}

// The locked variant of a discontinuous plain operation, or Op::Count.
Op locked_variant(Op op);
bool is_locked(Op op);

}  // namespace clyde::interp
