#include "interpreter/jit/native_code.hpp"

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <mutex>
#include <string_view>

namespace clyde::interp::jit {
namespace {

// LLVM's module, loaded once per process on first use and never unloaded
// (LLVM keeps global state for the life of the process).
struct Module {
  clyde_jit_compile_fn compile = nullptr;
  clyde_jit_release_fn release = nullptr;
  std::string why;
};

const Module& module() {
  static const Module m = [] {
    Module r;
    if (std::string_view(CLYDE_JIT_MODULE).empty()) {
      r.why = "Clyde was built without LLVM (llvm-14-dev): tapes are only interpreted";
      return r;
    }
    void* h = dlopen(CLYDE_JIT_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      r.why = std::string("cannot load the JIT's LLVM module: ") + (e ? e : CLYDE_JIT_MODULE);
      return r;
    }
    r.compile = reinterpret_cast<clyde_jit_compile_fn>(dlsym(h, kJitCompileSymbol));
    r.release = reinterpret_cast<clyde_jit_release_fn>(dlsym(h, kJitReleaseSymbol));
    if (!r.compile || !r.release) r.why = std::string(CLYDE_JIT_MODULE) + " lacks the JIT's functions";
    return r;
  }();
  return m;
}

// The interpreter's value of every plain operation (module_abi.hpp: what
// compiled code calls for a library function), each row of op_table.hpp
// compiled here with the tape's compiler and flags.
#define CLYDE_JIT_OP_FN(Name, name, operands, value)                   \
  [](double a, [[maybe_unused]] double b, [[maybe_unused]] double c) { \
    CLYDE_OPS_USING;                                                   \
    return static_cast<double>(value);                                 \
  },
#define CLYDE_JIT_NO_FN(...) nullptr,
constexpr clyde_jit_op_fn kOps[] = {
    CLYDE_OPS(CLYDE_JIT_OP_FN, CLYDE_JIT_NO_FN, CLYDE_JIT_NO_FN) nullptr};
#undef CLYDE_JIT_OP_FN
#undef CLYDE_JIT_NO_FN
static_assert(std::size(kOps) == op_count + 1);

void sincos_of(double x, double* s, double* c) { ::sincos(x, s, c); }

constexpr clyde_jit_functions kFunctions = {kOps, &sincos_of};

// Compilations and releases one at a time: the module's one LLJIT and its
// names are shared, and a tape's tier is compiled once even if two clones
// reach it together.
std::mutex& compiling() {
  static std::mutex m;
  return m;
}

}  // namespace

NativeCode::~NativeCode() {
  std::lock_guard lock(compiling());
  module().release(handle_);
}

bool available(std::string* why) {
  const Module& m = module();
  if (why) *why = m.why;
  return m.why.empty();
}

std::shared_ptr<const NativeCode> compile(std::span<const Instr> code, CallFn call,
                                          std::string* why) {
  if (!available(why)) return nullptr;
  char reason[256] = "";
  TapeFn fn = nullptr;
  void* handle =
      module().compile(code.data(), code.size(), &kFunctions, call, &fn, reason, sizeof reason);
  if (!handle) {
    if (why) *why = reason;
    return nullptr;
  }
  return std::make_shared<const NativeCode>(fn, handle);
}

Policy policy() {
  static const Policy p = [] {
    const char* v = std::getenv("CLYDE_JIT");
    const std::string_view s = v ? v : "";
    if (s == "off") return Policy::Off;
    if (s == "now") return Policy::Now;
    if (!s.empty() && s != "auto")
      std::fprintf(stderr, "clyde: CLYDE_JIT=%s is not off, now or auto; auto it is\n", v);
    return Policy::Auto;
  }();
  return p;
}

uint64_t runs_before_compiling(size_t instructions, Policy p) {
  switch (p) {
    case Policy::Off: return 0;
    case Policy::Now: return 1;
    case Policy::Auto: break;
  }
  // Compiled code saves about a nanosecond an operation (the thesis arm's
  // right-hand side: 1563 instructions interpreted, 1041 compiled, for 76
  // operations), and the first compilation in a process costs about 30 ms,
  // so a tape is compiled once it has run some 2e7 operations.
  constexpr uint64_t kOperations = 20'000'000;
  return kOperations / (instructions + 1) + 1;
}

Tier& Tier::operator=(const Tier& o) {
  if (this == &o) return *this;
  fn_.store(o.fn_.load(std::memory_order_acquire), std::memory_order_release);
  code_ = o.code_;
  runs_.store(o.runs_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  threshold_ = o.threshold_;
  failure_ = o.failure_;
  return *this;
}

void Tier::reset(size_t instructions) {
  fn_.store(nullptr, std::memory_order_release);
  code_.reset();
  runs_.store(0, std::memory_order_relaxed);
  threshold_ = instructions == 0 ? 0 : runs_before_compiling(instructions, policy());
  failure_.clear();
}

void Tier::compile(std::span<const Instr> code, CallFn call) const {
  std::lock_guard lock(compiling());
  if (fn_.load(std::memory_order_acquire)) return;
  std::string why;
  std::shared_ptr<const NativeCode> c = jit::compile(code, call, &why);
  if (!c) {
    failure_ = why;
    return;
  }
  code_ = std::move(c);
  fn_.store(code_->function(), std::memory_order_release);
}

}  // namespace clyde::interp::jit
