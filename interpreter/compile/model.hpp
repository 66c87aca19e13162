// The flat model assembled from checked systems: the slot table, the state
// vector layout, the statements sorted globally across systems, and the
// tapes that evaluate them. A Model is immutable once assembled; a run keeps
// its own slots (RunState), so one model runs many times.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "interpreter/check/checked_system.hpp"
#include "interpreter/compile/compiler.hpp"
#include "interpreter/compile/tape.hpp"

namespace clyde::interp {

// A named variable of some system, as the commands see it: its role in its
// system (check/variable_role.hpp) and the one fact the model adds, whether
// a connecting system feeds it.
struct ModelVariable {
  std::string name;  // as written
  std::string key;
  int system = -1;   // index into Model::systems()
  int var = -1;      // index into that system's variables
  uint32_t slot = 0;
  VarKind kind = VarKind::Auxiliary;
  bool output = false;
  bool connected = false;  // an input assigned by a connecting system
  double default_value = 0;

  bool is_state() const { return interp::is_state(kind); }
  // An input nothing connects: it keeps its default and behaves as a
  // parameter, so a system can be tried on its own.
  bool free_input() const { return kind == VarKind::Input && !connected; }
  // `par` may set it: parameters and free inputs, fixed for a run.
  bool settable_by_par() const { return kind == VarKind::Parameter || free_input(); }
};

// An assignment of some system, or a unit of work of a native block, in the
// global order.
struct Statement {
  int system = -1;
  const ast::Assignment* ast = nullptr;  // null for a block unit
  uint32_t target = 0;    // slot (the first of `writes` for a block unit)
  int variable = -1;      // ModelVariable written (the first, for a block unit)
  int discrete = -1;      // index into Model::discrete, or -1 (continuous)
  bool initial = false;   // INITIAL section
  int block = -1;         // index into Model::blocks() for a block unit
  int unit = -1;          // the unit of that block
  std::vector<uint32_t> writes;  // every slot written
};

// A native block in the model, with the slot of each of its variables.
struct BlockInstance {
  std::shared_ptr<Block> block;
  int system = -1;
  std::vector<uint32_t> slots;
  // It declares a discrete variable or a switching function, or samples:
  // only such blocks are asked on_event (others keep their evaluations
  // to the tapes).
  bool has_events = false;
};

// A variable of a native block that events concern: a switching function
// (its zero crossings are root functions after the modes') or a discrete
// variable (held between events, changed by the block's on_event/sample).
struct BlockEventVariable {
  int block = -1;     // index into Model::blocks()
  int var = -1;       // the block's variable index
  int variable = -1;  // the ModelVariable
  uint32_t slot = 0;
};

struct DiscreteSystem {
  int system = -1;
  std::vector<uint32_t> states, next;  // state slots and their NEW slots
  uint32_t tsamp = 0;
};

// A part of the event program: continuous statements, or the statements of
// one discrete system (run only when it is due).
struct EventSegment {
  int discrete = -1;
  Tape tape;
};

// A WHEN statement of some system: its condition's value is computed by the
// right-hand-side tape (its relations are locked modes, so the solver
// locates where they switch), and `tape` computes every reset's new value
// into its own slot, so that the states can take them all at once.
struct WhenReset {
  int state = -1;      // index into the continuous state vector
  int variable = -1;   // the ModelVariable reset
  uint32_t value = 0;  // slot of the new value
};

struct WhenEvent {
  int system = -1;
  const ast::When* ast = nullptr;
  uint32_t condition = 0;  // slot of the condition's value (rhs tape)
  std::vector<WhenReset> resets;
  // The condition depends (through any statements) on a state it resets,
  // so the reset is meant to end it: a ball's bounce, not `WHEN t > 1`.
  bool resets_its_condition = false;
  Tape tape;
};

// The model seen from outside as one system x' = f(x, u), y = g(x, u): what
// an analysis between chosen inputs and outputs (linearisation's A, B, C, D)
// starts from. Indices into Model::variables().
struct ModelIo {
  std::vector<int> states;   // continuous states, in the order of the state vector
  // Free inputs: the inputs nothing connects and the parameters, which a
  // run holds fixed (settable_by_par) and an analysis may vary as inputs.
  std::vector<int> inputs;
  std::vector<int> outputs;  // the OUTPUT variables of every system
};

// The name lookups below cost O(1) each (O(k) for k variables sharing a
// name): their indices are built once in assembly, so a command or a run
// that names every variable stays linear in the model's size.
class Model {
 public:
  static std::shared_ptr<const Model> assemble(std::vector<CheckedSystemPtr> systems,
                                               Diagnostics& diags);

  // The same model with clones of its native blocks (Block::clone), which
  // are the only part of a model a run changes (what their on_start
  // derives, sampled blocks' memory): the clone runs in another thread at
  // the same time as this model. Nothing is parsed or compiled again; the
  // tables and tapes are copied as they are (model_clone.cpp).
  std::shared_ptr<const Model> clone() const;

  const std::vector<CheckedSystemPtr>& systems() const { return systems_; }
  const std::vector<ModelVariable>& variables() const { return variables_; }
  const std::vector<Statement>& statements() const { return statements_; }

  int find_system(std::string_view key) const;
  // Variables named `key` in any system (several when names are shared).
  std::vector<int> find_variables(std::string_view key) const;
  // The variables a bare name can mean: those named `key`, except that an
  // input connected from elsewhere gives way to the variable it copies
  // (theta1 is ThreeLinkSys's state, not MQValue's input fed from it), and
  // the TIME variables of several systems count as one.
  std::vector<int> resolve_name(std::string_view key) const;
  int find_variable(std::string_view key, int system) const;
  std::string qualified_name(int variable) const;  // "theta1[ThreeLinkSys]"
  // The shortest unambiguous name: "theta1", or "x[proc]" when shared.
  std::string display_name(int variable) const;
  // The variables stored in `slot`, ascending: one, or several where a
  // connection made an input share the slot of what it copies (and the
  // TIME variables of all systems).
  std::span<const int> variables_in_slot(uint32_t slot) const;

  size_t slot_count() const { return initial_slots_.size(); }
  const std::vector<double>& initial_slots() const { return initial_slots_; }
  uint32_t time_slot() const { return time_slot_; }

  // Continuous states: variable indices, slots of values and derivatives.
  const std::vector<int>& state_variables() const { return state_vars_; }
  const std::vector<uint32_t>& state_slots() const { return state_slots_; }
  const std::vector<uint32_t>& derivative_slots() const { return derivative_slots_; }
  const std::vector<DiscreteSystem>& discrete() const { return discrete_; }
  // Discrete state variables (for initial values).
  const std::vector<int>& discrete_state_variables() const { return discrete_vars_; }

  // States, free inputs and outputs (ModelIo).
  const ModelIo& io() const { return io_; }

  const std::vector<BlockInstance>& blocks() const { return blocks_; }
  const std::vector<BlockCall>& calls() const { return calls_; }

  const Tape& per_run() const { return per_run_; }  // parameters -> derived constants
  const Tape& rhs() const { return rhs_; }          // what derivatives and roots need
  const Tape& rest() const { return rest_; }        // everything else continuous
  const std::vector<EventSegment>& events() const { return events_; }
  const std::vector<Mode>& modes() const { return modes_; }
  // Every root function: the modes' (Mode::first_root, n_roots), then one
  // per block switching function (root mode_root_count() + k is switches()[k]).
  int root_count() const { return n_roots_ + static_cast<int>(switches_.size()); }
  int mode_root_count() const { return n_roots_; }
  const std::vector<BlockEventVariable>& switches() const { return switches_; }
  const std::vector<BlockEventVariable>& block_discretes() const { return block_discretes_; }
  // Blocks whose sampled() is true, in the order they sample at one
  // instant: after the sampled blocks whose discrete variables their inputs
  // depend on, otherwise in the model's evaluation order (of their first unit).
  const std::vector<int>& sampled_blocks() const { return sampled_blocks_; }
  bool any_block_events() const { return any_block_events_; }
  // Where in order() a block's first unit, or a DISCRETE system's first
  // statement, is (order().size() for none): the order of things sampled
  // at one instant.
  size_t block_position(int block) const { return block_position_[block]; }
  size_t discrete_position(int discrete) const { return discrete_position_[discrete]; }
  const std::vector<WhenEvent>& whens() const { return whens_; }

  // A mode as the source writes it, for event reports:
  // "x < 1 in dx[sw] (sw.t:4)", "h < 0 in the WHEN at ball.t:9".
  std::string mode_description(int mode) const;
  // "WHEN h < 0 AND v < 0 (ball.t:9)".
  std::string when_description(int when) const;
  // "w[motor]": switch k's name.
  std::string switch_description(int k) const;

  // Statement indices in global evaluation order; whether one is part of
  // the right-hand-side tape.
  const std::vector<int>& order() const { return order_; }
  bool in_rhs(int statement) const { return in_rhs_[statement] != 0; }

  // Statements in evaluation order with the tape each went to, for
  // `list sorted` and tests.
  std::string sorted_listing() const;
  // "file:line" of a statement.
  std::string statement_place(int statement) const;

 private:
  friend class ModelBuilder;

  // Builds the indices below, once the variables, their slots and the
  // connections are final.
  void index_variables();

  struct KeyHash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  // key -> variables of that name, ascending
  std::unordered_map<std::string, std::vector<int>, KeyHash, std::equal_to<>> by_key_;
  std::vector<char> plain_name_;  // per variable: its bare name resolves to it alone
  // slot -> variables, as a compressed table: slot_vars_[slot_begin_[s] .. slot_begin_[s+1])
  std::vector<uint32_t> slot_begin_;
  std::vector<int> slot_vars_;

  std::vector<CheckedSystemPtr> systems_;
  std::vector<ModelVariable> variables_;
  std::vector<Statement> statements_;
  std::vector<int> order_;                 // statements in global order
  std::vector<char> in_rhs_;               // per statement
  std::vector<std::vector<int>> system_vars_;  // per system: var -> variable index
  std::vector<double> initial_slots_;
  uint32_t time_slot_ = 0;
  std::vector<int> state_vars_, discrete_vars_;
  std::vector<uint32_t> state_slots_, derivative_slots_;
  std::vector<DiscreteSystem> discrete_;
  ModelIo io_;
  Tape per_run_, rhs_, rest_;
  std::vector<EventSegment> events_;
  std::vector<Mode> modes_;
  int n_roots_ = 0;
  std::vector<WhenEvent> whens_;
  std::vector<BlockInstance> blocks_;
  std::vector<BlockEventVariable> switches_, block_discretes_;
  std::vector<int> sampled_blocks_;
  bool any_block_events_ = false;
  std::vector<size_t> block_position_, discrete_position_;
  std::vector<BlockCall> calls_;  // the tapes' Op::Call targets
};

using ModelPtr = std::shared_ptr<const Model>;

}  // namespace clyde::interp
