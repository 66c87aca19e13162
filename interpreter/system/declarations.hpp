// What a block writes in its constructor to declare a variable, one struct
// per role, meant for C++20 designated initialisers so that every field is
// named where it is set (as Drake's LeafSystem declares ports, state and
// parameters):
//   m_ = declare_parameter({.name = "m", .unit = "kg", .value = 1, .min = 0,
//                           .doc = "mass"});
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace clyde::interp {

struct ParameterDecl {
  std::string name = {};
  std::string unit = {};
  double value = 0;  // the default
  // Allowed values, checked by the framework at the start of every run and
  // by check_parameter(): min/max inclusive, above/below exclusive.
  std::optional<double> min = {}, above = {}, max = {}, below = {};
  bool integer = false;
  std::string doc = {};
};

struct StateDecl {
  std::string name = {};
  std::string unit = {};
  double value = 0;  // the initial value
  std::string doc = {};
  std::string derivative = {};  // its derivative's name (unit: unit/s)
  bool output = true;      // a state is an output unless said otherwise
};

struct InputDecl {
  std::string name = {};
  std::string unit = {};
  std::optional<double> value = {};  // the default when unconnected; none: must be connected
  std::string doc = {};
};

// The inputs an output depends on directly (its direct feedthrough). Left
// unsaid, an output depends on every input: a block that forgets errs on
// the safe side, as in Drake.
struct DependsOn {
  bool all_inputs = true;
  std::vector<int> inputs = {};
};
inline DependsOn on_inputs(std::vector<int> inputs) { return {.all_inputs = false, .inputs = std::move(inputs)}; }
inline DependsOn no_inputs() { return {.all_inputs = false, .inputs = {}}; }

struct OutputDecl {
  std::string name = {};
  std::string unit = {};
  std::string doc = {};
  DependsOn depends_on = {};
};

// A value the block computes that is neither an output nor a derivative,
// for `store`, `disp` and `plot`.
struct AuxiliaryDecl {
  std::string name = {};
  std::string unit = {};
  std::string doc = {};
  // The inputs it depends on directly, as for an output: M(q) of an arm
  // depends on none, so a controller may compute torques from it without
  // an algebraic loop. Left unsaid, every input.
  DependsOn depends_on = {};
};

// A value the block holds between events: a mode (a motor stuck or
// turning), a sampled controller's output, a generator's register. Only
// Block::on_event and Block::sample change it, so it is constant while the
// solver integrates and the derivatives stay smooth between events. Its
// initial value is `value` (or what `init` sets), at the start of every run.
struct DiscreteDecl {
  std::string name = {};
  std::string unit = {};
  double value = 0;
  std::string doc = {};
  bool output = true;  // readable by connections, as a state is
};

// A switching function: a value written by a unit (as an auxiliary) whose
// zero crossings the solver locates, as it does a parsed system's IF
// conditions; at each, the block's on_event is told which crossed and how.
// Its direct feedthrough as for an output.
struct SwitchDecl {
  std::string name = {};
  std::string unit = {};
  std::string doc = {};
  DependsOn depends_on = {};
};

}  // namespace clyde::interp
