// The face a native system (a block written in C++) shows the model: its
// variables with their roles, defaults, units and documentation, and the
// units of work it does, each with what it reads and writes, so that the
// model sorts blocks and parsed systems together and knows which outputs
// feed through from which inputs. Blocks include this header and nothing
// else of the interpreter.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

enum class BlockVarKind { Input, Output, State, Derivative, Parameter, Auxiliary, Time };

struct BlockVariable {
  std::string name;
  BlockVarKind kind = BlockVarKind::Auxiliary;
  double value = 0;        // parameter default, state initial value, input default
  bool has_value = false;  // an input without one must be connected
  std::string unit;        // "kg", "N m", "rad"; "" when dimensionless
  std::string doc;         // one line
  int paired = -1;         // a state's derivative / a derivative's state
  bool output = false;     // a state that is also an output
};

// One piece of evaluation: it reads some variables and writes others
// (indices into Block::variables()). An output is written by exactly one
// unit; what that unit reads is what the output depends on directly, so a
// block declares its feedthrough by how it splits its work.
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

class Block {
 public:
  virtual ~Block() = default;

  // Everything the block is, declared once (as a Drake LeafSystem's constructor).
  const std::vector<BlockVariable>& variables() const { return variables_; }
  const std::vector<BlockUnit>& units() const { return units_; }
  int find(std::string_view name) const;

  // Called at the start of every run, after the parameters are set (derive
  // what depends on them only). A non-empty return is an error that stops
  // the run before it begins.
  virtual std::string start(BlockValues& values) = 0;
  // Computes unit `unit`: reads its inputs from `values`, writes its outputs.
  virtual void evaluate(int unit, BlockValues& values) = 0;

 protected:
  int add(BlockVariable v);
  int add_state(std::string name, double initial, std::string unit, std::string doc,
                std::string derivative_name, bool output = true);
  void add_unit(std::vector<int> reads, std::vector<int> writes);

 private:
  std::vector<BlockVariable> variables_;
  std::vector<BlockUnit> units_;
};

// Makes a block from the arguments written after its name in `syst`
// (`arm:robot.dh:mq` gives {"robot.dh", "mq"}), or says why it cannot.
using BlockFactory =
    std::function<std::unique_ptr<Block>(const std::vector<std::string>& args, std::string& error)>;

struct BlockType {
  std::string name;     // lower case, as `syst` names it
  std::string summary;  // one line, for `help` and the block list
  BlockFactory make;
};

// The registry through which the interpreter finds blocks by name, without
// including their headers.
void register_block(BlockType type);
const BlockType* find_block_type(std::string_view lower_name);
std::vector<std::string> block_type_names();

}  // namespace clyde::interp
