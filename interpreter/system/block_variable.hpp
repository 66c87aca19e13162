// One variable of a native block as the model sees it: its role, default,
// unit, documentation, allowed range and, for an output, the inputs it
// depends on directly. Blocks make these through Block's declare_* calls
// (declarations.hpp), never by hand.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace clyde::interp {

// Discrete: a value held between events (a mode, a sampled output), changed
// only by Block::on_event and Block::sample. Switch: a switching function,
// written by a unit like an auxiliary, whose zero crossings the solver locates.
enum class BlockVarKind { Input, Output, State, Derivative, Parameter, Auxiliary, Time, Discrete, Switch };

// The values a parameter (or a block argument) may take: each bound is
// optional; `min`/`max` are inclusive, `above`/`below` exclusive.
struct Range {
  std::optional<double> min = {}, above = {}, max = {}, below = {};
  bool integer = false;
};

struct BlockVariable {
  std::string name = {};
  BlockVarKind kind = BlockVarKind::Auxiliary;
  double value = 0;        // parameter default, state initial value, input default
  bool has_value = false;  // an input without one must be connected
  std::string unit = {};        // "kg", "N m/rad", "rad"; "" when dimensionless
  std::string doc = {};         // one line
  int paired = -1;         // a state's derivative / a derivative's state
  bool output = false;     // a state or discrete variable that is also an output
  Range range = {};             // a parameter's allowed values
  // An output's direct feedthrough: the inputs (variable indices) it depends on.
  std::vector<int> depends_on = {};
};

}  // namespace clyde::interp
