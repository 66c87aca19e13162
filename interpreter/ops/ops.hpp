// The operations of the evaluation tape and their scalar meaning, shared by
// the tape interpreter and the constant evaluator so both agree bit for bit.
// Everything here is expanded from the rows of op_table.hpp.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "interpreter/ops/op_table.hpp"

namespace clyde::interp {

#define CLYDE_OP_ENUM(Name, ...) Name,
enum class Op : uint8_t { CLYDE_OPS(CLYDE_OP_ENUM, CLYDE_OP_ENUM, CLYDE_OP_ENUM) Count };
#undef CLYDE_OP_ENUM

inline constexpr size_t op_count = static_cast<size_t>(Op::Count);

enum class OpKind : uint8_t { Plain, Special, Locked };

struct OpInfo {
  std::string_view name;
  int operands;  // slots read among a, b, c
  OpKind kind;
  Op plain;      // the operation itself, or the one a locked operation locks
  int roots;     // root functions of a locked operation, else 0
};

#define CLYDE_OP_PLAIN_INFO(Name, name, operands, value) {name, operands, OpKind::Plain, Op::Name, 0},
#define CLYDE_OP_SPECIAL_INFO(Name, name, operands) {name, operands, OpKind::Special, Op::Name, 0},
#define CLYDE_OP_LOCKED_INFO(Name, name, operands, Plain, roots, mode, value) \
  {name, operands, OpKind::Locked, Op::Plain, roots},
// One row per operation, and a last one for Op::Count (no operation).
inline constexpr std::array<OpInfo, op_count + 1> op_infos = {
    {CLYDE_OPS(CLYDE_OP_PLAIN_INFO, CLYDE_OP_SPECIAL_INFO, CLYDE_OP_LOCKED_INFO)
         {"?", 0, OpKind::Special, Op::Count, 0}}};
#undef CLYDE_OP_PLAIN_INFO
#undef CLYDE_OP_SPECIAL_INFO
#undef CLYDE_OP_LOCKED_INFO

constexpr const OpInfo& op_info(Op op) { return op_infos[static_cast<size_t>(op)]; }
constexpr int op_operands(Op op) { return op_info(op).operands; }
constexpr bool is_locked(Op op) { return op_info(op).kind == OpKind::Locked; }

// The locked variant of each plain operation, or Op::Count.
inline constexpr std::array<Op, op_count + 1> locked_variants = [] {
  std::array<Op, op_count + 1> v{};
  v.fill(Op::Count);
  for (size_t i = 0; i < op_count; ++i)
    if (op_infos[i].kind == OpKind::Locked) v[static_cast<size_t>(op_infos[i].plain)] = Op(i);
  return v;
}();

// The locked variant of a discontinuous plain operation, or Op::Count.
constexpr Op locked_variant(Op op) { return locked_variants[static_cast<size_t>(op)]; }

// A locked row locks a plain operation of as many operands.
static_assert([] {
  for (const OpInfo& o : op_infos)
    if (o.kind == OpKind::Locked &&
        (op_info(o.plain).kind != OpKind::Plain || op_info(o.plain).operands != o.operands ||
         o.roots < 1))
      return false;
  return true;
}());

std::string_view op_name(Op op);

// Templates, so that the rows of op_table.hpp evaluate dual numbers too
// (ops/dual.hpp): a sign is a plain number (its derivative is zero), a
// modulus differentiates as a - b floor(a/b).
template <typename T>
double sign_of(const T& x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
// mod(a, b) = a - b floor(a/b): the result takes b's sign; mod(a, 0) = a.
template <typename T>
T mod_of(const T& a, const T& b) {
  using std::floor;
  return b == 0 ? a : a - b * floor(a / b);
}
inline double truth(bool b) { return b ? 1.0 : 0.0; }
// min(a, b) and max(a, b) as C's fmin and fmax (a NaN operand gives way),
// and a of two equal operands (0 and -0 compare equal). fmin leaves that
// zero's sign to the implementation, and GCC's inline expansion and the C
// library's differ, so it is said here, once, for the tape, its JIT,
// constant evaluation and dual numbers (whose derivative is the chosen
// operand's).
template <typename T>
T min_of(const T& a, const T& b) { return b != b || a <= b ? a : b; }
template <typename T>
T max_of(const T& a, const T& b) { return b != b || a >= b ? a : b; }

// The plain (unlocked) value of an operation; NaN for the special ones.
inline double apply(Op op, double a, double b = 0, double c = 0) {
#define CLYDE_OP_APPLY(Name, name, operands, value) \
  case Op::Name: return value;
#define CLYDE_OP_NONE(...)
  CLYDE_OPS_USING;
  switch (op_info(op).plain) {
    CLYDE_OPS(CLYDE_OP_APPLY, CLYDE_OP_NONE, CLYDE_OP_NONE)
    default: return std::nan("");
  }
#undef CLYDE_OP_APPLY
#undef CLYDE_OP_NONE
}

}  // namespace clyde::interp
