// One instruction of the evaluation tape (compile/tape.hpp): an operation
// over slots of a model's slot array. Here, below the tape, so that the JIT
// (interpreter/jit) reads the same instructions the tape interprets.
#pragma once

#include <cstdint>

#include "interpreter/ops/ops.hpp"

namespace clyde::interp {

struct Instr {
  Op op;
  uint32_t dst;
  uint32_t a, b, c;  // operand slots; for locked operations c is the mode index
};

}  // namespace clyde::interp
