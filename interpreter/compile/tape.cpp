#include "interpreter/compile/tape.hpp"

#include "interpreter/system/block.hpp"

#include <cmath>
#include <exception>
#include <sstream>
#include <type_traits>
#include <utility>

namespace clyde::interp {
namespace {

static_assert(op_info(Op::SinCos).kind == OpKind::Special &&
                  op_info(Op::Call).kind == OpKind::Special,
              "execute() runs SinCos and Call by hand");

// Threaded dispatch (GCC's labels as values): each operation jumps straight
// to the next one's code through a table, instead of back to one switch
// with its range check. Every operation but the special ones is a label
// expanded from its row in ops/op_table.hpp; a special one without its
// label fails the build (a label used but not defined).
#define CLYDE_TAPE_LABEL(Name, ...) &&op_##Name,
// Sealed (Tape::seal), the end mark stops the run; otherwise a count down
// (one instruction fewer than comparing with the end).
// Threaded (Tape::Threaded), the instruction holds its label.
#define CLYDE_TAPE_NEXT                                   \
  if constexpr (!Sealed)                                  \
    if (--left == 0) return;                              \
  ++in;                                                   \
  CLYDE_TAPE_DISPATCH
#define CLYDE_TAPE_DISPATCH                                \
  if constexpr (kThreaded)                                 \
    goto* in->code;                                        \
  else                                                     \
    goto* labels[static_cast<size_t>(in->op)];

// I: Instr, or Tape::Threaded (sealed, modes locked: run()). With `table`
// set, only gives this evaluator's labels (indexed by Op) for Tape::seal().
// No cross-jumping: GCC would otherwise share the store-and-dispatch tail of
// the operations, one jump more each.
template <bool Update, bool Sealed, typename I = Instr>
[[gnu::optimize("no-crossjumping")]] inline void execute(const Tape& tape, const I* in, double* s,
                                                          const double* modes_in,
                                                          double* modes_out, const double* forced,
                                                          const void* const** table = nullptr) {
  CLYDE_OPS_USING;
  constexpr bool kThreaded = std::is_same_v<I, Tape::Threaded>;
  static_assert(!kThreaded || (Sealed && !Update));
  static const void* const labels[] = {
      CLYDE_OPS(CLYDE_TAPE_LABEL, CLYDE_TAPE_LABEL, CLYDE_TAPE_LABEL) && op_Count};
  static_assert(sizeof(labels) / sizeof(labels[0]) == op_count + 1);
  if (table) {
    *table = labels;
    return;
  }
  [[maybe_unused]] size_t left = tape.code.size();
  if (!Sealed && left == 0) return;
  CLYDE_TAPE_DISPATCH
  // References, so that an operand an operation does not read is not loaded.
#define CLYDE_TAPE_PLAIN(Name, name, operands, value) \
  op_##Name : {                                       \
    [[maybe_unused]] const double a = s[in->a];       \
    [[maybe_unused]] const double& b = s[in->b];      \
    [[maybe_unused]] const double& c = s[in->c];      \
    s[in->dst] = (value);                             \
    CLYDE_TAPE_NEXT                                   \
  }
#define CLYDE_TAPE_LOCKED(Name, name, operands, Plain, roots, mode, value) \
  op_##Name : {                                                            \
    [[maybe_unused]] const double a = s[in->a];                            \
    [[maybe_unused]] const double& b = s[in->b];                           \
    double m;                                                              \
    if constexpr (Update) {                                                \
      m = (mode);                                                          \
      if (forced && !std::isnan(forced[in->c])) m = forced[in->c];         \
      modes_out[in->c] = m;                                                \
    } else {                                                               \
      m = modes_in[in->c];                                                 \
    }                                                                      \
    s[in->dst] = (value);                                                  \
    CLYDE_TAPE_NEXT                                                        \
  }
#define CLYDE_TAPE_SPECIAL(...)
  CLYDE_OPS(CLYDE_TAPE_PLAIN, CLYDE_TAPE_SPECIAL, CLYDE_TAPE_LOCKED)
op_SinCos:
  ::sincos(s[in->a], &s[in->dst], &s[in->c]);
  CLYDE_TAPE_NEXT
op_Call: {
  const BlockCall& call = (*tape.calls)[in->c];
  BlockValues values(s, call.slots);
  call.block->evaluate(call.unit, values);
  CLYDE_TAPE_NEXT
}
op_Count:  // the end mark of a sealed tape; elsewhere nothing
  if constexpr (Sealed) return;
  CLYDE_TAPE_NEXT
#undef CLYDE_TAPE_PLAIN
#undef CLYDE_TAPE_LOCKED
#undef CLYDE_TAPE_SPECIAL
}

#undef CLYDE_TAPE_LABEL
#undef CLYDE_TAPE_NEXT
#undef CLYDE_TAPE_DISPATCH

// What native code calls for Op::Call. An exception must not cross the
// compiled frames: it waits here until the native run returns.
thread_local std::exception_ptr block_failure;
void call_block(const void* context, double* s, uint32_t c) {
  try {
    const BlockCall& call = (*static_cast<const Tape*>(context)->calls)[c];
    BlockValues values(s, call.slots);
    call.block->evaluate(call.unit, values);
  } catch (...) {
    if (!block_failure) block_failure = std::current_exception();
  }
}

void run_native(jit::TapeFn f, const Tape& tape, double* slots, const double* modes) {
  f(slots, modes, &tape);
  if (block_failure) [[unlikely]]
    std::rethrow_exception(std::exchange(block_failure, nullptr));
}

}  // namespace

void Tape::seal() {
  sealed_.assign(code.begin(), code.end());
  sealed_.push_back({Op::Count, 0, 0, 0, 0});
  const void* const* labels = nullptr;
  execute<false, true, Threaded>(*this, nullptr, nullptr, nullptr, nullptr, nullptr, &labels);
  threaded_.clear();
  threaded_.reserve(sealed_.size());
  for (const Instr& in : sealed_)
    threaded_.push_back({labels[static_cast<size_t>(in.op)], in.dst, in.a, in.b, in.c});
  threaded_bytes_ = reinterpret_cast<const char*>(code.data() + code.size()) -
                    reinterpret_cast<const char*>(code.data());
  tier_.reset(code.size());
}

void run(const Tape& tape, double* slots, const double* modes) {
  if (const Tape::Threaded* in = tape.threaded()) {
    const jit::Tier& tier = tape.tier();
    if (jit::TapeFn f = tier.native()) return run_native(f, tape, slots, modes);
    if (tier.count()) [[unlikely]] {
      tier.compile(tape.code, &call_block);
      if (jit::TapeFn f = tier.native()) return run_native(f, tape, slots, modes);
    }
    execute<false, true>(tape, in, slots, modes, nullptr, nullptr);
  } else
    execute<false, false>(tape, tape.code.data(), slots, modes, nullptr, nullptr);
}

bool compile_native(const Tape& tape, std::string* why) {
  if (!tape.threaded()) {
    if (why) *why = "the tape is not sealed";
    return false;
  }
  tape.tier().compile(tape.code, &call_block);
  if (why) *why = tape.tier().failure();
  return tape.tier().native() != nullptr;
}

void run_updating(const Tape& tape, double* slots, double* modes, const double* forced) {
  if (const Instr* in = tape.sealed())
    execute<true, true>(tape, in, slots, modes, modes, forced);
  else
    execute<true, false>(tape, tape.code.data(), slots, modes, modes, forced);
}

void mode_roots(const std::vector<Mode>& modes, const double* s, const double* mv, double* g) {
  for (size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    double* out = g + m.first_root;
    switch (m.op) {
      case Op::AbsM:
      case Op::SignM: out[0] = s[m.a]; break;
      case Op::FloorM:
        out[0] = s[m.a] - mv[i];
        out[1] = s[m.a] - (mv[i] + 1);
        break;
      default: out[0] = s[m.a] - s[m.b]; break;
    }
  }
}

double mode_after_crossing(const Mode& mode, double current, int which, int direction) {
  const bool rising = direction > 0;
  switch (mode.op) {
    case Op::LtM:
    case Op::LeM: return rising ? 0 : 1;
    case Op::GtM:
    case Op::GeM: return rising ? 1 : 0;
    case Op::EqM: return 0;
    case Op::NeM: return 1;
    case Op::AbsM: return rising ? 1 : 0;
    case Op::SignM: return rising ? 1 : -1;
    case Op::MinM: return rising ? 0 : 1;  // a rose above b: b is the minimum
    case Op::MaxM: return rising ? 1 : 0;
    case Op::FloorM:
      if (which == 0) return rising ? current : current - 1;
      return rising ? current + 1 : current;
    default: return current;
  }
}

std::string disassemble(const Tape& tape) {
  std::ostringstream out;
  for (const Instr& in : tape.code) {
    out << "s" << in.dst << " = " << op_name(in.op) << " s" << in.a;
    switch (in.op) {
      case Op::SinCos: out << " (cos to s" << in.c << ")"; break;
      case Op::Call: out << " (block call " << in.c << ")"; break;
      default:
        if (op_operands(in.op) >= 2) out << " s" << in.b;
        if (op_operands(in.op) >= 3) out << " s" << in.c;
        if (is_locked(in.op)) out << " m" << in.c;
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace clyde::interp
