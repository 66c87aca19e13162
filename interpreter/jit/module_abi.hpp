// The boundary between the JIT room (native_code.cpp, in every Clyde
// program) and its LLVM module (llvm_module.cpp, a shared object loaded on
// first use): C functions, so that LLVM's 100 MB library is mapped only by
// a process that compiles a tape, not by every `clyde` that starts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "interpreter/ops/instr.hpp"

extern "C" {

// A compiled tape: runs the instructions in order over `slots`, locked
// operations reading `modes`; `context` is passed to the block calls.
using clyde_jit_tape_fn = void (*)(double* slots, const double* modes, const void* context);
// What a compiled tape calls for Op::Call: block call `call` of `context`.
using clyde_jit_call_fn = void (*)(const void* context, double* slots, uint32_t call);

// An operation's value as the interpreter computes it (its row of
// ops/op_table.hpp compiled in the JIT's room with the interpreter's
// compiler and flags): what the compiled code calls for every operation
// that is a library function (sin, pow, floor, ...), so that it gets the
// interpreter's bits even where a compiler expands a function inline.
using clyde_jit_op_fn = double (*)(double a, double b, double c);
// sincos(x, &sin, &cos), likewise.
using clyde_jit_sincos_fn = void (*)(double x, double* sin, double* cos);
struct clyde_jit_functions {
  const clyde_jit_op_fn* ops;  // indexed by Op; nullptr where not a function
  clyde_jit_sincos_fn sincos;
};

// Compiles `n` instructions. Returns a handle that owns the code (release it
// with clyde_jit_release) and sets *fn, or returns nullptr with the reason
// in `why` (at most why_size bytes, terminated).
using clyde_jit_compile_fn = void* (*)(const clyde::interp::Instr* code, size_t n,
                                        const clyde_jit_functions* functions,
                                        clyde_jit_call_fn call, clyde_jit_tape_fn* fn, char* why,
                                        size_t why_size);
using clyde_jit_release_fn = void (*)(void* handle);
}

// The names the module exports them by.
inline constexpr const char* kJitCompileSymbol = "clyde_jit_compile";
inline constexpr const char* kJitReleaseSymbol = "clyde_jit_release";
