// The one list of the tape's operations, a row each, in enum order. The enum
// Op, op_name, each operation's operand count, apply() (ops.hpp), the locked
// variants and the tape's dispatch (compile/tape.cpp) are all expanded from
// these rows, so adding an operation is adding a row (and, for a SPECIAL
// row, its case in the tape, which the compiler then demands), and its case
// in the JIT's emitter (jit/llvm_module.cpp: a tape with an operation it
// does not know stays interpreted, and tests/interpreter/jit fails).
//
// PLAIN(Name, "name", operands, value)
//   `value` is an expression of the operand values a, b, c.
// SPECIAL(Name, "name", operands)
//   run by hand in the tape: more than one result (sincos) or none (call).
// LOCKED(Name, "name", operands, Plain, roots, mode, value)
//   Plain with its branch locked between solver events. `mode` is the branch
//   taken from the operands a, b when modes are updated; `value` is the
//   result from the mode m and the operands; `roots` is the number of root
//   functions that watch for the switch (compile/tape.cpp mode_roots).
//
// The helpers the expressions use (truth, sign_of, mod_of, min_of, max_of)
// are in ops.hpp.
// The expressions call functions unqualified (`sin(a)`, not `std::sin(a)`)
// and the helpers are templates, so that the same rows evaluate doubles
// (with `using std::sin` and the others in scope, CLYDE_OPS_USING) and the
// dual numbers of automatic differentiation (ops/dual.hpp, found by
// argument-dependent lookup): no second table of derivative formulas.
#pragma once

#define CLYDE_OPS(PLAIN, SPECIAL, LOCKED)                                   \
  PLAIN(Copy, "copy", 1, a)                                                 \
  /* arithmetic */                                                          \
  PLAIN(Add, "add", 2, a + b)                                               \
  PLAIN(Sub, "sub", 2, a - b)                                               \
  PLAIN(Mul, "mul", 2, a * b)                                               \
  PLAIN(Div, "div", 2, a / b)                                               \
  PLAIN(Neg, "neg", 1, -a)                                                  \
  PLAIN(Pow, "pow", 2, pow(a, b))                                      \
  PLAIN(Square, "square", 1, a * a)                                         \
  PLAIN(Cube, "cube", 1, a * a * a)                                         \
  /* functions of one argument */                                           \
  PLAIN(Sin, "sin", 1, sin(a))                                         \
  PLAIN(Cos, "cos", 1, cos(a))                                         \
  PLAIN(Tan, "tan", 1, tan(a))                                         \
  PLAIN(Asin, "asin", 1, asin(a))                                      \
  PLAIN(Acos, "acos", 1, acos(a))                                      \
  PLAIN(Atan, "atan", 1, atan(a))                                      \
  PLAIN(Sinh, "sinh", 1, sinh(a))                                      \
  PLAIN(Cosh, "cosh", 1, cosh(a))                                      \
  PLAIN(Tanh, "tanh", 1, tanh(a))                                      \
  PLAIN(Exp, "exp", 1, exp(a))                                         \
  PLAIN(Log, "log", 1, log(a))                                         \
  PLAIN(Log10, "log10", 1, log10(a))                                   \
  PLAIN(Sqrt, "sqrt", 1, sqrt(a))                                      \
  PLAIN(Abs, "abs", 1, fabs(a))                                        \
  PLAIN(Sign, "sign", 1, sign_of(a))                                        \
  PLAIN(Floor, "floor", 1, floor(a))                                   \
  /* functions of two arguments */                                          \
  PLAIN(Atan2, "atan2", 2, atan2(a, b))                                \
  PLAIN(Min, "min", 2, min_of(a, b))                                        \
  PLAIN(Max, "max", 2, max_of(a, b))                                        \
  PLAIN(Mod, "mod", 2, mod_of(a, b))                                        \
  /* relations and logic: 1 for true, 0 for false; any non-zero is true */  \
  PLAIN(Lt, "lt", 2, truth(a < b))                                          \
  PLAIN(Le, "le", 2, truth(a <= b))                                         \
  PLAIN(Gt, "gt", 2, truth(a > b))                                          \
  PLAIN(Ge, "ge", 2, truth(a >= b))                                         \
  PLAIN(Eq, "eq", 2, truth(a == b))                                         \
  PLAIN(Ne, "ne", 2, truth(a != b))                                         \
  PLAIN(And, "and", 2, truth(a != 0 && b != 0))                             \
  PLAIN(Or, "or", 2, truth(a != 0 || b != 0))                               \
  PLAIN(Not, "not", 1, truth(a == 0))                                       \
  PLAIN(Select, "select", 3, a != 0 ? b : c)                                \
  /* dst = sin(a) and slot c = cos(a): one call where a tape needs both */  \
  SPECIAL(SinCos, "sincos", 1)                                              \
  /* fused pairs, with the two roundings of the unfused pair */             \
  PLAIN(MulAdd, "muladd", 3, a * b + c)                                     \
  PLAIN(MulSub, "mulsub", 3, a * b - c)                                     \
  PLAIN(SubMul, "submul", 3, c - a * b)                                     \
  PLAIN(MulMul, "mulmul", 3, a * b * c)                                     \
  PLAIN(MulDiv, "muldiv", 3, a * b / c)                                     \
  PLAIN(AddAdd, "addadd", 3, a + b + c)                                     \
  PLAIN(AddDiv, "adddiv", 3, (a + b) / c)                                   \
  PLAIN(SubMulBy, "submulby", 3, (a - b) * c)                               \
  PLAIN(NegDiv, "negdiv", 2, -a / b)                                        \
  PLAIN(MulNegDiv, "mulnegdiv", 3, -(a * b) / c)                            \
  /* locked: the mode index is in the instruction's c */                    \
  LOCKED(LtM, "lt.m", 2, Lt, 1, truth(a < b), m)                            \
  LOCKED(LeM, "le.m", 2, Le, 1, truth(a <= b), m)                           \
  LOCKED(GtM, "gt.m", 2, Gt, 1, truth(a > b), m)                            \
  LOCKED(GeM, "ge.m", 2, Ge, 1, truth(a >= b), m)                           \
  LOCKED(EqM, "eq.m", 2, Eq, 1, truth(a == b), m)                           \
  LOCKED(NeM, "ne.m", 2, Ne, 1, truth(a != b), m)                           \
  LOCKED(AbsM, "abs.m", 1, Abs, 1, truth(a >= 0), m != 0 ? a : -a)          \
  /* a sign locked at 0 (its operand started exactly at zero) follows the   \
     operand until the first crossing locks it */                           \
  LOCKED(SignM, "sign.m", 1, Sign, 1, sign_of(a), m != 0 ? m : sign_of(a))  \
  LOCKED(MinM, "min.m", 2, Min, 1, truth(a <= b), m != 0 ? a : b)           \
  LOCKED(MaxM, "max.m", 2, Max, 1, truth(a >= b), m != 0 ? a : b)           \
  LOCKED(FloorM, "floor.m", 1, Floor, 2, floor(a), m)                  \
  /* run native block call c (Tape::calls) */                               \
  SPECIAL(Call, "call", 0)

// The std functions the rows call, for a scope that evaluates doubles.
#define CLYDE_OPS_USING                                                     \
  using std::pow, std::sin, std::cos, std::tan, std::asin, std::acos,       \
      std::atan, std::sinh, std::cosh, std::tanh, std::exp, std::log,       \
      std::log10, std::sqrt, std::fabs, std::floor, std::atan2
