// Native code for an evaluation tape, compiled by LLVM (llvm_module.cpp) and
// bit for bit the interpreter's results; and the tier that decides when a
// tape is worth compiling.
//
// A tape is interpreted first. Once it has run enough times that compiling
// it pays, it is compiled and runs natively from then on. Measured here:
// the first compilation in a process costs about 30 ms (loading LLVM and
// making its JIT; 57 MB more resident), each later one about 6 ms for
// the thesis arm's right-hand side (76 operations). The
// environment variable CLYDE_JIT chooses otherwise: `off` (interpret
// always), `now` (compile at the first run), `auto` (the default).
// Where LLVM's module cannot be loaded or a tape cannot be compiled, the
// tape keeps being interpreted; nothing else changes.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "interpreter/jit/module_abi.hpp"
#include "interpreter/ops/instr.hpp"

namespace clyde::interp::jit {

using TapeFn = clyde_jit_tape_fn;
using CallFn = clyde_jit_call_fn;

// One compiled tape; the code lives as long as this does.
class NativeCode {
 public:
  NativeCode(TapeFn fn, void* handle) : fn_(fn), handle_(handle) {}
  ~NativeCode();
  NativeCode(const NativeCode&) = delete;
  NativeCode& operator=(const NativeCode&) = delete;
  TapeFn function() const { return fn_; }

 private:
  TapeFn fn_;
  void* handle_;
};

// Compiles `code` (block calls through `call`); nullptr with the reason in
// `why` when LLVM's module is missing or the code cannot be compiled.
std::shared_ptr<const NativeCode> compile(std::span<const Instr> code, CallFn call,
                                          std::string* why = nullptr);

// Whether LLVM's module could be loaded (loading it if not yet tried), and
// if not, why.
bool available(std::string* why = nullptr);

enum class Policy { Off, Now, Auto };
// CLYDE_JIT's choice, read once.
Policy policy();

// How many interpreted runs of a tape of `instructions` pay for compiling
// it under `p`; 0 for never.
uint64_t runs_before_compiling(size_t instructions, Policy p);

// A tape's native tier: its compiled code once compiled, and the count of
// interpreted runs until then. Copies share the code (it is immutable, so
// clones of a model in other threads run it too).
class Tier {
 public:
  Tier() = default;
  Tier(const Tier& o) { *this = o; }
  Tier& operator=(const Tier& o);

  // The compiled code, or nullptr.
  TapeFn native() const { return fn_.load(std::memory_order_acquire); }
  // Forgets any code (the tape's code changed) and sets the count for a
  // tape of `instructions`.
  void reset(size_t instructions);
  // Counts an interpreted run; true once, at the run that should compile.
  bool count() const {
    // Not an atomic increment: a lost count among threads only delays.
    const uint64_t n = runs_.load(std::memory_order_relaxed) + 1;
    runs_.store(n, std::memory_order_relaxed);
    return n == threshold_;
  }
  // Compiles `code` and, if that works, makes native() return it.
  void compile(std::span<const Instr> code, CallFn call) const;
  // Why the last compile() failed ("" if none did).
  const std::string& failure() const { return failure_; }

 private:
  mutable std::atomic<TapeFn> fn_{nullptr};
  mutable std::shared_ptr<const NativeCode> code_;
  mutable std::atomic<uint64_t> runs_{0};
  uint64_t threshold_ = 0;  // 0: never
  mutable std::string failure_;
};

}  // namespace clyde::interp::jit
