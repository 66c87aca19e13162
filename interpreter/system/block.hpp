// The face a native system (a block written in C++) shows the model: its
// variables with their roles, defaults, units, ranges and documentation,
// declared once in its constructor, and the units of work it does, each
// with what it reads and writes, so that the model sorts blocks and parsed
// systems together and knows which outputs feed through from which inputs.
// Blocks include this header (and parameter_range.hpp to check their
// arguments) and nothing else of the interpreter.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "interpreter/system/analytic_response.hpp"
#include "interpreter/system/block_registry.hpp"
#include "interpreter/system/block_variable.hpp"
#include "interpreter/system/declarations.hpp"

namespace clyde::interp {

// One piece of evaluation: it reads some variables and writes others
// (indices into Block::variables()). An output is written by exactly one
// unit. The reads are derived from the declarations: the inputs the unit's
// outputs and auxiliaries depend on, or every input for a unit that writes
// derivatives.
struct BlockUnit {
  std::vector<int> reads;
  std::vector<int> writes;
};

// A block's variables in the slots of one run.
class BlockValues {
 public:
  BlockValues(double* slots, const uint32_t* slot_of) : s_(slots), slot_(slot_of) {}
  double get(int var) const { return s_[slot_[var]]; }
  void set(int var, double v) { s_[slot_[var]] = v; }

 private:
  double* s_;
  const uint32_t* slot_;
};

// What a run tells a block at an event (Block::on_event).
struct BlockEvent {
  double t = 0;
  bool start = false;  // the start of a run, before its first point is stored
  // The block's switching functions (variable indices) whose zero crossing
  // the solver located at t, with the direction: +1 rising, -1 falling.
  // Empty at the start, after a sample instant, a WHEN reset, or a crossing
  // of some other block's or system's switch.
  std::vector<std::pair<int, int>> crossed = {};
};

class Block {
 public:
  virtual ~Block() = default;

  // Everything the block is, declared once (as a Drake LeafSystem's constructor).
  const std::vector<BlockVariable>& variables() const { return variables_; }
  const std::vector<BlockUnit>& units() const { return units_; }
  int find(std::string_view name) const;

  // Called at the start of every run, after the parameters are set: checks
  // every parameter against its declared range, then lets the block derive
  // what depends on them (on_start). A non-empty return is an error that
  // stops the run before it begins.
  std::string start(BlockValues& values);
  // Computes unit `unit`: reads its inputs from `values`, writes its outputs.
  virtual void evaluate(int unit, BlockValues& values) = 0;

  // A copy with its own per-run state (what on_start derived, a sampled
  // block's memory, scratch space), so that a clone of the model runs in
  // another thread (Model::clone). Derive through Cloneable below rather
  // than writing it: the copy constructor is then the clone, and a block
  // whose members are values is cloned right without a line of its own.
  virtual std::unique_ptr<Block> clone() const = 0;

  // A block that knows its transfer function exactly returns it (valid for
  // the parameters of its last start()); others return null and are
  // linearised like any system.
  virtual const AnalyticResponse* analytic() const { return nullptr; }

  // Events. At the start of every run, after every located zero crossing
  // (of this block's switching functions or anything else's), after every
  // sample instant and after every WHEN reset, each block may change its
  // discrete variables and set its own states (a motor that sticks sets its
  // speed to exactly 0) from the values in `values`, all up to date at
  // event.t. It returns whether it changed anything; the model is then
  // evaluated again and the blocks asked again (a bounded number of times),
  // and the solver restarts from the new values.
  virtual bool on_event(const BlockEvent& /*event*/, BlockValues& /*values*/) { return false; }

  // A sampled block (as a DISCRETE system): sample() runs at exact
  // instants, the first at the start of every run, each next one the time it
  // returned (> t; +infinity for none), reading the block's inputs and
  // writing its discrete variables. Blocks due at the same instant sample in
  // the model's evaluation order, each seeing what those before it wrote.
  virtual bool sampled() const { return false; }
  virtual double sample(double /*t*/, BlockValues& /*values*/) {
    return std::numeric_limits<double>::infinity();
  }

  // A block that can differentiate unit `unit` itself (the Newton iterations
  // of an implicit solver and linearisation use it) writes into `d`, zeroed
  // by the caller, d(unit's writes, in order) / d(every variable, by index)
  // at the point in `values`, and returns true. Columns of parameters are
  // not used (what start() derives from them is differenced by the caller).
  // A block that returns false has its units differenced.
  virtual bool jacobian(int /*unit*/, BlockValues& /*values*/, Eigen::MatrixXd& /*d*/) {
    return false;
  }

 protected:
  // Each returns the new variable's index.
  int declare_parameter(ParameterDecl d);
  int declare_input(InputDecl d);
  // Declares the state and its derivative (derivative_of() finds it).
  int declare_state(StateDecl d);
  int declare_output(OutputDecl d);
  int declare_auxiliary(AuxiliaryDecl d);
  int declare_discrete(DiscreteDecl d);
  int declare_switch(SwitchDecl d);  // written by a unit, as an auxiliary
  int declare_time();  // the block reads time as this variable
  int derivative_of(int state) const { return variables_[state].paired; }

  // A unit of work writing these outputs, derivatives and auxiliaries, done
  // by evaluate(returned index). Declare it after the inputs.
  int declare_unit(std::vector<int> writes);

  // After the parameters passed their range checks: derive what depends on
  // them; return "" or an error.
  virtual std::string on_start(BlockValues&) { return ""; }

 private:
  int add(BlockVariable v);
  void note_all_inputs(int v, bool all);
  std::vector<int> inputs() const;

  std::vector<BlockVariable> variables_;
  std::vector<BlockUnit> units_;
  std::vector<char> on_all_inputs_;  // per variable: an output declared without depends_on
};

// Derive a block as `class Motor final : public Cloneable<Motor>` (or
// `Cloneable<SpringBeam, ArmBlock>` under another block): clone() copies the
// most derived class. A block holding pointers into itself or shared mutable
// state must give it a copy constructor that makes the copy independent.
template <class Derived, class Base = Block>
class Cloneable : public Base {
 public:
  using Base::Base;
  std::unique_ptr<Block> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

// Ways a block's declarations contradict themselves: an output, derivative,
// switch or auxiliary written by no unit or by two, a discrete variable
// written by a unit, an output depending on a
// variable that is no input, a unit mixing outputs of narrower feedthrough
// with derivatives, a parameter's default outside its range. Empty for a well-made block; the tests ask every
// registered block.
std::vector<std::string> declaration_problems(const Block& block);

}  // namespace clyde::interp
