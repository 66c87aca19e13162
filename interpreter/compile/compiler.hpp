// Compiles sorted assignments to tapes. Common subexpressions are computed
// once (values are numbered by operation and operand slots), constants are
// folded, and whatever depends only on parameters is hoisted to a per-run
// tape, so the tape run at every right-hand-side evaluation holds only work
// that changes with time and state.
#pragma once

#include <functional>
#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "interpreter/compile/tape.hpp"
#include "lang/ast.hpp"

namespace clyde::interp {

// How often a slot's value changes: never, once per run, or during a run.
enum class Variability : uint8_t { Const, Run, Dynamic };

// The model's slot array while it is being built: initial values and
// variability of every named variable, constant and temporary.
class SlotTable {
 public:
  uint32_t add(double initial, Variability v);
  uint32_t constant(double value);
  size_t size() const { return initial_.size(); }
  double& initial(uint32_t slot) { return initial_[slot]; }
  Variability& variability(uint32_t slot) { return variability_[slot]; }
  const std::vector<double>& initial_values() const { return initial_; }

 private:
  std::vector<double> initial_;
  std::vector<Variability> variability_;
  std::unordered_map<uint64_t, uint32_t> constants_;
};

class Compiler {
 public:
  using Resolve = std::function<uint32_t(const ast::Ref&)>;

  explicit Compiler(SlotTable& slots) : slots_(slots) {}

  // Starts a tape. With lock_modes, discontinuous operations that change
  // during a run become locked modes with root functions (the right-hand
  // side tape); otherwise they are evaluated plainly.
  void begin(bool lock_modes);
  // Starts compiling INITIAL statements: everything goes to the per-run tape.
  void begin_initial();

  // target = expr. `statement` identifies the statement in reports, or
  // `when` the WHEN whose condition or reset this is.
  void assign(uint32_t target, const ast::Expr& expr, const Resolve& resolve,
              uint32_t statement, int when = -1);

  // A unit of a native block: `call` indexes the model's call table; the
  // written slots become dynamic.
  void call(uint32_t call, const std::vector<uint32_t>& writes);

  Tape finish();          // the tape started by begin()
  Tape take_per_run();    // everything hoisted so far, in dependency order

  const std::vector<Mode>& modes() const { return modes_; }
  int root_count() const { return n_roots_; }

 private:
  using Key = std::tuple<Op, uint32_t, uint32_t, uint32_t>;
  uint32_t value(const ast::Expr& e);
  void set_origin(const ast::Expr& e) {
    origin_offset_ = e.offset;
    origin_end_ = e.end;
  }
  uint32_t chain(const ast::Expr& e);
  // Operands beyond the operation's count (ops/op_table.hpp) are ignored.
  uint32_t emit(Op op, uint32_t a, uint32_t b = 0, uint32_t c = 0);
  Variability variability_of(uint32_t a, uint32_t b, uint32_t c, int arity);

  SlotTable& slots_;
  const Resolve* resolve_ = nullptr;
  uint32_t statement_ = 0;
  int when_ = -1;
  // The source range of the expression whose operation emit() makes (for a
  // locked mode's Mode::text_offset/text_end).
  uint32_t origin_offset_ = 0, origin_end_ = 0;
  bool lock_modes_ = false;
  bool initial_phase_ = false;

  std::vector<Instr> per_run_, current_;
  std::map<Key, uint32_t> per_run_values_, current_values_;
  size_t per_run_start_ = 0, current_start_ = 0;  // code sizes when assign() began
  Key last_per_run_key_{}, last_current_key_{};    // of the last instruction emitted
  std::vector<Mode> modes_;
  int n_roots_ = 0;
  std::vector<char> temporary_;  // per slot: a temporary made by emit()
};

}  // namespace clyde::interp
