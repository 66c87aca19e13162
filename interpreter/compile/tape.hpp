// The evaluation tape: a flat list of operations over a slot array (all
// variables, constants and temporaries of a model), so that evaluating a
// model while integrating never walks a syntax tree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "interpreter/jit/native_code.hpp"
#include "interpreter/ops/instr.hpp"
#include "interpreter/ops/ops.hpp"

namespace clyde::interp {

// A discontinuous operation whose branch is locked between solver events.
// Its value changes only when the solver has located, by root finding, the
// time where one of its root functions crosses zero.
struct Mode {
  Op op;             // the locked operation (LtM ... FloorM)
  uint32_t a, b;     // operand slots (b unused by AbsM, SignM, FloorM)
  int first_root;    // index of its first root function
  int n_roots;       // 2 for FloorM, otherwise 1
  uint32_t where;    // index into the model's statement table (for reports)
  // The source text of the relation or call it came from, [text_offset,
  // text_end) in its system's file, so that events read like the source
  // ("x < 1"), and the WHEN whose condition it is in (then `where` is unused).
  uint32_t text_offset = 0, text_end = 0;
  int when = -1;
};

class Block;

// What an Op::Call instruction runs: a unit of a native block, with the
// slots of the block's variables.
struct BlockCall {
  Block* block = nullptr;
  int unit = 0;
  const uint32_t* slots = nullptr;
};

struct Tape {
  std::vector<Instr> code;
  const std::vector<BlockCall>* calls = nullptr;  // owned by the model
  size_t size() const { return code.size(); }
  bool empty() const { return code.empty(); }
  // Copies the code with an end mark (Op::Count) after it, which run() then
  // executes without testing for the end at every instruction. The compiler
  // seals what it finishes; code changed afterwards must be sealed again
  // (a tape never sealed, or whose code has grown or shrunk since, runs its
  // code as it is, counting). Sealing also starts the native tier afresh: a
  // sealed tape is compiled to machine code once it has run often enough
  // (jit/native_code.hpp) and then runs that.
  void seal();
  // The sealed copy if it is one of the present code, else nullptr.
  const Instr* sealed() const {
    return sealed_.size() == code.size() + 1 ? sealed_.data() : nullptr;
  }

  // An instruction of the sealed copy that run() executes: with the address
  // of its operation's code in the evaluator (tape.cpp) in place of the
  // operation, so that dispatching is one indirect jump through the
  // instruction, not a load of the operation and of its table entry.
  struct Threaded {
    const void* code;
    uint32_t dst, a, b, c;
  };
  const Threaded* threaded() const {
    // The code's length in bytes, which needs no division by an
    // instruction's size (run() asks at every evaluation).
    const auto bytes = reinterpret_cast<const char*>(code.data() + code.size()) -
                       reinterpret_cast<const char*>(code.data());
    return !threaded_.empty() && bytes == threaded_bytes_ ? threaded_.data() : nullptr;
  }
  // The native tier of the sealed code (used while threaded() is).
  const jit::Tier& tier() const { return tier_; }

 private:
  std::vector<Instr> sealed_;
  std::vector<Threaded> threaded_;
  std::ptrdiff_t threaded_bytes_ = 0;  // of the code threaded_ copies
  jit::Tier tier_;
};

// Evaluates with every mode locked at its current value.
void run(const Tape& tape, double* slots, const double* modes);

// Compiles a sealed tape to native code now, whatever CLYDE_JIT says, so
// that run() runs that from here on. False, with the reason in `why`, when
// the tape is not sealed or cannot be compiled (then it stays interpreted).
bool compile_native(const Tape& tape, std::string* why = nullptr);

// Evaluates afresh, writing each mode's value from its operands, or from
// `forced` where forced[i] is not NaN (after a root crossing the operands sit
// on the switching point and the crossing's direction decides).
void run_updating(const Tape& tape, double* slots, double* modes, const double* forced);

// Root function values of every mode (as many as Mode::n_roots each).
void mode_roots(const std::vector<Mode>& modes, const double* slots,
                const double* mode_values, double* g);

// The mode value implied by root function `which` of `mode` having crossed
// zero rising (+1) or falling (-1).
double mode_after_crossing(const Mode& mode, double current, int which, int direction);

// One line per instruction, for `list tape` and tests.
std::string disassemble(const Tape& tape);

}  // namespace clyde::interp
