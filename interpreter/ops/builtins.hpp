// The functions and constants a Clyde expression may call: name, arity and
// the tape operation that computes it (ops/op_table.hpp gives the arity).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "interpreter/ops/ops.hpp"
#include "lang/ast.hpp"

namespace clyde::interp {

struct Builtin {
  std::string_view name;
  Op op;
  int min_args;
  int max_args;  // -1: any number >= min_args (min, max)
};

const Builtin* find_builtin(std::string_view lower_name);
const std::vector<Builtin>& builtins();

// The operation of a unary or binary operator of the language.
Op unary_op(ast::UnaryOp op);
Op binary_op(ast::BinaryOp op);

// Built-in constants (pi).
std::optional<double> builtin_constant(std::string_view lower_name);

}  // namespace clyde::interp
