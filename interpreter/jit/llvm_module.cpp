// The JIT's LLVM module: a tape's instructions as one LLVM function, in the
// tape's order, compiled by LLVM's ORC LLJIT for this machine.
//
// Bit for bit the interpreter's results: every operation is the IEEE
// operation of its row in ops/op_table.hpp, in the row's order, with no
// fast-math flag (so no contraction into fused multiply-adds, no
// reassociation), and every library function (sin, pow, floor, ...) is the
// interpreter's own, called by address (module_abi.hpp), so LLVM can neither
// fold it nor swap it for another implementation. A slot's value is kept in a
// register from its first load or store to the next call; every result is
// still stored, since the tape's callers read its slots.
#include <llvm-c/Analysis.h>
#include <llvm-c/Core.h>
#include <llvm-c/Error.h>
#include <llvm-c/LLJIT.h>
#include <llvm-c/Orc.h>
#include <llvm-c/Target.h>
#include <llvm-c/TargetMachine.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "interpreter/jit/module_abi.hpp"

namespace {

using clyde::interp::Instr;
using clyde::interp::Op;

struct Emitter {
  LLVMContextRef ctx;
  LLVMBuilderRef b;
  LLVMTypeRef dbl, i64, i32, ptr;
  LLVMValueRef slots, modes, context;
  const clyde_jit_functions* functions;
  std::vector<LLVMValueRef> cache, mode_cache;

  LLVMValueRef number(double v) { return LLVMConstReal(dbl, v); }
  LLVMValueRef address(const void* p, LLVMTypeRef fn_type) {
    return LLVMConstIntToPtr(LLVMConstInt(i64, reinterpret_cast<uintptr_t>(p), 0),
                             LLVMPointerType(fn_type, 0));
  }
  LLVMValueRef slot_address(uint32_t i) {
    LLVMValueRef index = LLVMConstInt(i64, i, 0);
    return LLVMBuildInBoundsGEP2(b, dbl, slots, &index, 1, "");
  }
  LLVMValueRef get(uint32_t i) {
    if (i >= cache.size()) cache.resize(i + 1, nullptr);
    if (!cache[i]) cache[i] = LLVMBuildLoad2(b, dbl, slot_address(i), "");
    return cache[i];
  }
  void set(uint32_t i, LLVMValueRef v) {
    LLVMBuildStore(b, v, slot_address(i));
    if (i >= cache.size()) cache.resize(i + 1, nullptr);
    cache[i] = v;
  }
  // A call clobbers every register: values are loaded again from their
  // slots (where they are stored already) rather than kept across it, which
  // the register allocator would do by spilling each to the stack.
  void after_call() {
    std::fill(cache.begin(), cache.end(), nullptr);
    std::fill(mode_cache.begin(), mode_cache.end(), nullptr);
  }
  LLVMValueRef mode(uint32_t i) {  // modes do not change during a run
    if (i >= mode_cache.size()) mode_cache.resize(i + 1, nullptr);
    if (!mode_cache[i]) {
      LLVMValueRef index = LLVMConstInt(i64, i, 0);
      mode_cache[i] = LLVMBuildLoad2(b, dbl, LLVMBuildInBoundsGEP2(b, dbl, modes, &index, 1, ""), "");
    }
    return mode_cache[i];
  }

  // The interpreter's own value of a function operation (module_abi.hpp),
  // with the operands it reads and zeros for the others.
  LLVMValueRef function(const Instr& in) {
    const int n = clyde::interp::op_operands(in.op);
    LLVMValueRef args[] = {n > 0 ? get(in.a) : number(0), n > 1 ? get(in.b) : number(0),
                           n > 2 ? get(in.c) : number(0)};
    LLVMTypeRef params[] = {dbl, dbl, dbl};
    LLVMTypeRef t = LLVMFunctionType(dbl, params, 3, 0);
    const void* f = reinterpret_cast<const void*>(functions->ops[static_cast<size_t>(in.op)]);
    LLVMValueRef r = LLVMBuildCall2(b, t, address(f, t), args, 3, "");
    after_call();
    return r;
  }

  LLVMValueRef add(LLVMValueRef x, LLVMValueRef y) { return LLVMBuildFAdd(b, x, y, ""); }
  LLVMValueRef sub(LLVMValueRef x, LLVMValueRef y) { return LLVMBuildFSub(b, x, y, ""); }
  LLVMValueRef mul(LLVMValueRef x, LLVMValueRef y) { return LLVMBuildFMul(b, x, y, ""); }
  LLVMValueRef div(LLVMValueRef x, LLVMValueRef y) { return LLVMBuildFDiv(b, x, y, ""); }
  LLVMValueRef neg(LLVMValueRef x) { return LLVMBuildFNeg(b, x, ""); }
  // C++'s <, <=, >, >=, == are ordered (false with a NaN), != is unordered.
  LLVMValueRef cmp(LLVMRealPredicate p, LLVMValueRef x, LLVMValueRef y) {
    return LLVMBuildFCmp(b, p, x, y, "");
  }
  LLVMValueRef nonzero(LLVMValueRef x) { return cmp(LLVMRealUNE, x, number(0)); }
  LLVMValueRef pick(LLVMValueRef c, LLVMValueRef x, LLVMValueRef y) {
    return LLVMBuildSelect(b, c, x, y, "");
  }
  LLVMValueRef truth(LLVMValueRef c) { return pick(c, number(1), number(0)); }
  // ops.hpp: sign_of(x) = x > 0 ? 1 : (x < 0 ? -1 : 0).
  LLVMValueRef sign_of(LLVMValueRef x) {
    return pick(cmp(LLVMRealOGT, x, number(0)), number(1),
                pick(cmp(LLVMRealOLT, x, number(0)), number(-1), number(0)));
  }
  // Emits one instruction; false for an operation this emitter does not know.
  bool emit(const Instr& in, clyde_jit_call_fn block_call) {
    auto a = [&] { return get(in.a); };
    auto b_ = [&] { return get(in.b); };
    auto c = [&] { return get(in.c); };
    auto m = [&] { return mode(in.c); };
    LLVMValueRef v = nullptr;
    switch (in.op) {
      case Op::Copy: v = a(); break;
      case Op::Add: v = add(a(), b_()); break;
      case Op::Sub: v = sub(a(), b_()); break;
      case Op::Mul: v = mul(a(), b_()); break;
      case Op::Div: v = div(a(), b_()); break;
      case Op::Neg: v = neg(a()); break;
      case Op::Pow:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sqrt:
      case Op::Abs:
      case Op::Floor:
      case Op::Atan2:
      case Op::Mod: v = function(in); break;
      // ops.hpp: min_of(a, b) = b != b || a <= b ? a : b, max_of likewise.
      case Op::Min: v = pick(LLVMBuildOr(b, cmp(LLVMRealUNE, b_(), b_()), cmp(LLVMRealOLE, a(), b_()), ""), a(), b_()); break;
      case Op::Max: v = pick(LLVMBuildOr(b, cmp(LLVMRealUNE, b_(), b_()), cmp(LLVMRealOGE, a(), b_()), ""), a(), b_()); break;
      case Op::Sign: v = sign_of(a()); break;
      case Op::Square: v = mul(a(), a()); break;
      case Op::Cube: v = mul(mul(a(), a()), a()); break;
      case Op::Lt: v = truth(cmp(LLVMRealOLT, a(), b_())); break;
      case Op::Le: v = truth(cmp(LLVMRealOLE, a(), b_())); break;
      case Op::Gt: v = truth(cmp(LLVMRealOGT, a(), b_())); break;
      case Op::Ge: v = truth(cmp(LLVMRealOGE, a(), b_())); break;
      case Op::Eq: v = truth(cmp(LLVMRealOEQ, a(), b_())); break;
      case Op::Ne: v = truth(cmp(LLVMRealUNE, a(), b_())); break;
      case Op::And: v = truth(LLVMBuildAnd(b, nonzero(a()), nonzero(b_()), "")); break;
      case Op::Or: v = truth(LLVMBuildOr(b, nonzero(a()), nonzero(b_()), "")); break;
      case Op::Not: v = truth(cmp(LLVMRealOEQ, a(), number(0))); break;
      case Op::Select: v = pick(nonzero(a()), b_(), c()); break;
      case Op::MulAdd: v = add(mul(a(), b_()), c()); break;
      case Op::MulSub: v = sub(mul(a(), b_()), c()); break;
      case Op::SubMul: v = sub(c(), mul(a(), b_())); break;
      case Op::MulMul: v = mul(mul(a(), b_()), c()); break;
      case Op::MulDiv: v = div(mul(a(), b_()), c()); break;
      case Op::AddAdd: v = add(add(a(), b_()), c()); break;
      case Op::AddDiv: v = div(add(a(), b_()), c()); break;
      case Op::SubMulBy: v = mul(sub(a(), b_()), c()); break;
      case Op::NegDiv: v = div(neg(a()), b_()); break;
      case Op::MulNegDiv: v = div(neg(mul(a(), b_())), c()); break;
      case Op::LtM:
      case Op::LeM:
      case Op::GtM:
      case Op::GeM:
      case Op::EqM:
      case Op::NeM:
      case Op::FloorM: v = m(); break;
      case Op::AbsM: v = pick(nonzero(m()), a(), neg(a())); break;
      case Op::SignM: v = pick(nonzero(m()), m(), sign_of(a())); break;
      case Op::MinM:
      case Op::MaxM: v = pick(nonzero(m()), a(), b_()); break;
      case Op::SinCos: {
        LLVMTypeRef params[] = {dbl, ptr, ptr};
        LLVMTypeRef t = LLVMFunctionType(LLVMVoidTypeInContext(ctx), params, 3, 0);
        LLVMValueRef args[] = {a(), slot_address(in.dst), slot_address(in.c)};
        LLVMBuildCall2(b, t, address(reinterpret_cast<const void*>(functions->sincos), t), args, 3, "");
        after_call();
        return true;
      }
      case Op::Call: {
        LLVMTypeRef params[] = {LLVMPointerType(LLVMInt8TypeInContext(ctx), 0), ptr, i32};
        LLVMTypeRef t = LLVMFunctionType(LLVMVoidTypeInContext(ctx), params, 3, 0);
        LLVMValueRef args[] = {context, slots, LLVMConstInt(i32, in.c, 0)};
        LLVMBuildCall2(b, t, address(reinterpret_cast<const void*>(block_call), t), args, 3, "");
        after_call();  // and the block may have written any slot
        return true;
      }
      default: return false;
    }
    set(in.dst, v);
    return true;
  }
};

void say(char* why, size_t size, const std::string& text) {
  if (size == 0) return;
  std::snprintf(why, size, "%s", text.c_str());
}

// Takes an LLVM error's message (and frees the error).
std::string message(LLVMErrorRef e) {
  char* m = LLVMGetErrorMessage(e);
  std::string s = m;
  LLVMDisposeErrorMessage(m);
  return s;
}

// A tape's code generation: LLVM's default level (greedy register
// allocation, instruction scheduling) for a tape of up to kOptimisedSize
// instructions, the lowest (fast instruction selection and register
// allocation, linear in the tape) above. The tape's function is already what
// it should be, one basic block of operations in order; the default level
// makes it a few per cent faster, at a cost that grows faster than the tape.
// Measured here: the thesis arm's right-hand side (76 operations) compiles
// in 6.6 ms to 1041 instructions an evaluation at the default level, in
// about 1 ms to 1079 at the lowest (the interpreter: 1563); a chain of 300
// masses (600 statements) added about 50 ms to a whole process at the
// lowest, 150 to 250 ms at the default (LLVM's loading included).
constexpr size_t kOptimisedSize = 500;

// One LLJIT for each level, made at its first compilation and kept to the
// end of the process. Its callers (native_code.cpp) compile one tape at a
// time.
struct Jit {
  LLVMOrcLLJITRef jit = nullptr;
  std::string error;
};

Jit make_jit(LLVMCodeGenOptLevel level) {
  Jit r;
  LLVMInitializeNativeTarget();
  LLVMInitializeNativeAsmPrinter();
  LLVMOrcLLJITBuilderRef builder = LLVMOrcCreateLLJITBuilder();
  char* triple = LLVMGetDefaultTargetTriple();
  char* cpu = LLVMGetHostCPUName();
  char* features = LLVMGetHostCPUFeatures();
  LLVMTargetRef target = nullptr;
  char* error = nullptr;
  if (!LLVMGetTargetFromTriple(triple, &target, &error)) {
    LLVMTargetMachineRef tm = LLVMCreateTargetMachine(target, triple, cpu, features, level,
                                                      LLVMRelocDefault, LLVMCodeModelJITDefault);
    LLVMOrcLLJITBuilderSetJITTargetMachineBuilder(
        builder, LLVMOrcJITTargetMachineBuilderCreateFromTargetMachine(tm));
  }
  LLVMDisposeMessage(error);
  LLVMDisposeMessage(triple);
  LLVMDisposeMessage(cpu);
  LLVMDisposeMessage(features);
  if (LLVMErrorRef err = LLVMOrcCreateLLJIT(&r.jit, builder)) {
    r.error = "LLVM: " + message(err);
    r.jit = nullptr;
  }
  return r;
}

Jit& shared_jit(size_t instructions) {
  if (instructions <= kOptimisedSize) {
    static Jit optimised = make_jit(LLVMCodeGenLevelDefault);
    return optimised;
  }
  static Jit fast = make_jit(LLVMCodeGenLevelNone);
  return fast;
}

// Unique names for the tapes' functions.
uint64_t tapes = 0;

// Frees a tape's code.
void release(LLVMOrcResourceTrackerRef tracker) {
  if (LLVMErrorRef err = LLVMOrcResourceTrackerRemove(tracker)) LLVMConsumeError(err);
  LLVMOrcReleaseResourceTracker(tracker);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) void* clyde_jit_compile(const Instr* code, size_t n,
                                                               const clyde_jit_functions* functions,
                                                               clyde_jit_call_fn block_call,
                                                               clyde_jit_tape_fn* fn, char* why,
                                                               size_t why_size) {
  LLVMOrcThreadSafeContextRef tsc = LLVMOrcCreateNewThreadSafeContext();
  LLVMContextRef ctx = LLVMOrcThreadSafeContextGetContext(tsc);
  LLVMModuleRef mod = LLVMModuleCreateWithNameInContext("tape", ctx);
  Emitter e{};
  e.ctx = ctx;
  e.functions = functions;
  e.dbl = LLVMDoubleTypeInContext(ctx);
  e.i64 = LLVMInt64TypeInContext(ctx);
  e.i32 = LLVMInt32TypeInContext(ctx);
  e.ptr = LLVMPointerType(e.dbl, 0);
  LLVMTypeRef params[] = {e.ptr, e.ptr, LLVMPointerType(LLVMInt8TypeInContext(ctx), 0)};
  LLVMTypeRef type = LLVMFunctionType(LLVMVoidTypeInContext(ctx), params, 3, 0);
  const std::string name = "tape" + std::to_string(++tapes);
  LLVMValueRef f = LLVMAddFunction(mod, name.c_str(), type);
  // Unwind tables, so that an exception from a block call passes through.
  LLVMAddAttributeAtIndex(f, LLVMAttributeFunctionIndex,
                          LLVMCreateEnumAttribute(ctx, LLVMGetEnumAttributeKindForName("uwtable", 7), 0));
  e.slots = LLVMGetParam(f, 0);
  e.modes = LLVMGetParam(f, 1);
  e.context = LLVMGetParam(f, 2);
  e.b = LLVMCreateBuilderInContext(ctx);
  LLVMPositionBuilderAtEnd(e.b, LLVMAppendBasicBlockInContext(ctx, f, "entry"));
  bool known = true;
  for (size_t i = 0; i < n && known; ++i) {
    known = e.emit(code[i], block_call);
    if (!known)
      say(why, why_size,
          "the JIT does not know operation " + std::string(clyde::interp::op_info(code[i].op).name));
  }
  LLVMBuildRetVoid(e.b);
  LLVMDisposeBuilder(e.b);
  if (!known || LLVMVerifyModule(mod, LLVMReturnStatusAction, nullptr)) {
    if (known) say(why, why_size, "LLVM rejected the function it was given");
    LLVMDisposeModule(mod);
    LLVMOrcDisposeThreadSafeContext(tsc);
    return nullptr;
  }
  LLVMOrcThreadSafeModuleRef tsm = LLVMOrcCreateNewThreadSafeModule(mod, tsc);
  LLVMOrcDisposeThreadSafeContext(tsc);  // the module holds it
  Jit& j = shared_jit(n);
  if (!j.jit) {
    say(why, why_size, j.error);
    LLVMOrcDisposeThreadSafeModule(tsm);
    return nullptr;
  }
  // Each tape's code under a tracker of its own, so that it can be freed.
  LLVMOrcResourceTrackerRef tracker =
      LLVMOrcJITDylibCreateResourceTracker(LLVMOrcLLJITGetMainJITDylib(j.jit));
  if (LLVMErrorRef err = LLVMOrcLLJITAddLLVMIRModuleWithRT(j.jit, tracker, tsm)) {
    say(why, why_size, "LLVM: " + message(err));
    LLVMOrcDisposeThreadSafeModule(tsm);
    LLVMOrcReleaseResourceTracker(tracker);
    return nullptr;
  }
  LLVMOrcExecutorAddress address = 0;
  if (LLVMErrorRef err = LLVMOrcLLJITLookup(j.jit, &address, name.c_str())) {
    say(why, why_size, "LLVM: " + message(err));
    release(tracker);
    return nullptr;
  }
  *fn = reinterpret_cast<clyde_jit_tape_fn>(address);
  return tracker;
}

__attribute__((visibility("default"))) void clyde_jit_release(void* handle) {
  release(static_cast<LLVMOrcResourceTrackerRef>(handle));
}
}
