// The assembly of a Model from checked systems, step by step (build() runs
// them in order). Each step is one file of this room:
//   slots.cpp       a slot for every variable; the state and discrete layout
//   statements.cpp  the statements of every system and the units of blocks
//   wiring.cpp      connections between systems, and what each statement reads
//   inputs.cpp      defaults for the inputs nothing connects
//   schedule.cpp    the global order, or the algebraic loop that prevents one
//   block_events.cpp blocks' switching functions, discrete variables, sampling order
//   rhs_marking.cpp the statements the derivatives need
//   tapes.cpp       the tapes
//   whens.cpp       WHEN statements: their slots, reads, code and checks
//   model_io.cpp    the model's states, free inputs and outputs (Model::io)
// Internal to compile/: the rest of the interpreter sees only Model.
#pragma once

#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "interpreter/compile/model.hpp"

namespace clyde::interp {

class ModelBuilder {
 public:
  ModelBuilder(std::vector<CheckedSystemPtr> systems, Diagnostics& diags);
  std::shared_ptr<const Model> build();

 private:
  const CheckedSystem& sys(int s) const { return *m_->systems_[s]; }
  std::vector<std::string> system_names() const;

  // slots.cpp
  void unique_system_names();
  void allocate_variables();
  uint32_t slot_of(int system, int var) const;
  int discrete_of(int system) const;

  // statements.cpp
  void collect_statements();
  void add_statement(int s, const ast::Assignment* a, int variable, bool initial);
  void add_block(int s);
  void bind_block_slots();

  // wiring.cpp
  void connect(int s, const ast::Assignment* a);
  void alias_plain_connections();
  int resolve_qualified(const CheckedSystem& from, const ast::Ref& ref, bool report = true);
  int64_t slot_for(const Statement& st, const ast::Ref& r);
  void resolve_reads();

  // inputs.cpp
  void unconnected_inputs();

  // block_events.cpp
  void collect_block_events();
  void order_sampled_blocks();

  // tapes.cpp
  void compile_tapes();

  // whens.cpp
  void collect_whens();
  std::vector<uint32_t> when_condition_reads();
  // The conditions (into the right-hand-side tape being compiled), or each
  // WHEN's tape of new values.
  void compile_whens(Compiler& c, bool conditions);
  void check_whens();

  // model_io.cpp
  void describe_io();

  Diagnostics& diags_;
  std::shared_ptr<Model> m_;
  SlotTable slots_;
  std::unordered_map<size_t, int> discrete_index_;  // system -> Model::discrete() index
  // input variable -> the connecting system and statement that assign it
  std::unordered_map<int, std::pair<int, const ast::Assignment*>> connection_of_;
  struct PendingConnection {
    int system;
    const ast::Assignment* ast;
    int input;
  };
  std::vector<PendingConnection> pending_connections_;
  std::vector<std::vector<uint32_t>> reads_;  // per statement: the slots it reads
  std::vector<int> initial_order_;
};

}  // namespace clyde::interp
