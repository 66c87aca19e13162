#include "interpreter/system/block.hpp"

#include <algorithm>
#include <cctype>

#include "interpreter/system/parameter_range.hpp"

namespace clyde::interp {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

int Block::find(std::string_view name) const {
  const std::string key = lower(name);
  for (size_t i = 0; i < variables_.size(); ++i)
    if (lower(variables_[i].name) == key) return static_cast<int>(i);
  return -1;
}

std::string Block::start(BlockValues& values) {
  for (size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].kind == BlockVarKind::Parameter)
      if (auto problem = check_parameter(*this, static_cast<int>(i), values.get(static_cast<int>(i))))
        return *problem;
  return on_start(values);
}

int Block::add(BlockVariable v) {
  variables_.push_back(std::move(v));
  return static_cast<int>(variables_.size()) - 1;
}

std::vector<int> Block::inputs() const {
  std::vector<int> out;
  for (size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].kind == BlockVarKind::Input) out.push_back(static_cast<int>(i));
  return out;
}

int Block::declare_parameter(ParameterDecl d) {
  return add({.name = std::move(d.name), .kind = BlockVarKind::Parameter, .value = d.value,
              .has_value = true, .unit = std::move(d.unit), .doc = std::move(d.doc),
              .range = {.min = d.min, .above = d.above, .max = d.max, .below = d.below,
                        .integer = d.integer}});
}

int Block::declare_input(InputDecl d) {
  return add({.name = std::move(d.name), .kind = BlockVarKind::Input, .value = d.value.value_or(0),
              .has_value = d.value.has_value(), .unit = std::move(d.unit), .doc = std::move(d.doc)});
}

int Block::declare_state(StateDecl d) {
  const std::string derivative_unit = d.unit.empty() ? "1/s" : d.unit + "/s";
  const int s = add({.name = std::move(d.name), .kind = BlockVarKind::State, .value = d.value,
                     .has_value = true, .unit = std::move(d.unit), .doc = std::move(d.doc),
                     .output = d.output});
  const int der = add({.name = std::move(d.derivative), .kind = BlockVarKind::Derivative,
                       .unit = derivative_unit, .doc = "derivative of " + variables_[s].name,
                       .paired = s});
  variables_[s].paired = der;
  return s;
}

int Block::declare_output(OutputDecl d) {
  const int v = add({.name = std::move(d.name), .kind = BlockVarKind::Output,
                     .unit = std::move(d.unit), .doc = std::move(d.doc),
                     .depends_on = std::move(d.depends_on.inputs)});
  note_all_inputs(v, d.depends_on.all_inputs);
  return v;
}

int Block::declare_auxiliary(AuxiliaryDecl d) {
  const int v = add({.name = std::move(d.name), .kind = BlockVarKind::Auxiliary,
                     .unit = std::move(d.unit), .doc = std::move(d.doc),
                     .depends_on = std::move(d.depends_on.inputs)});
  note_all_inputs(v, d.depends_on.all_inputs);
  return v;
}

int Block::declare_discrete(DiscreteDecl d) {
  return add({.name = std::move(d.name), .kind = BlockVarKind::Discrete, .value = d.value,
              .has_value = true, .unit = std::move(d.unit), .doc = std::move(d.doc),
              .output = d.output});
}

int Block::declare_switch(SwitchDecl d) {
  const int v = add({.name = std::move(d.name), .kind = BlockVarKind::Switch,
                     .unit = std::move(d.unit), .doc = std::move(d.doc),
                     .depends_on = std::move(d.depends_on.inputs)});
  note_all_inputs(v, d.depends_on.all_inputs);
  return v;
}

// "Every input" is resolved when a unit writes the variable, after the inputs are declared.
void Block::note_all_inputs(int v, bool all) {
  if (!all) return;
  on_all_inputs_.resize(variables_.size(), 0);
  on_all_inputs_[static_cast<size_t>(v)] = 1;
}

int Block::declare_time() {
  return add({.name = "t", .kind = BlockVarKind::Time, .unit = "s", .doc = "time"});
}

int Block::declare_unit(std::vector<int> writes) {
  // Linear in the block's size (an arm of 128 links has 18 thousand variables).
  const std::vector<int> all = inputs();
  std::vector<int> reads;
  std::vector<char> seen(variables_.size(), 0);
  auto read = [&](int v) {
    if (!seen[static_cast<size_t>(v)]) reads.push_back(v);
    seen[static_cast<size_t>(v)] = 1;
  };
  for (int w : writes) {
    BlockVariable& v = variables_[static_cast<size_t>(w)];
    if (v.kind == BlockVarKind::Output || v.kind == BlockVarKind::Auxiliary ||
        v.kind == BlockVarKind::Switch) {
      if (static_cast<size_t>(w) < on_all_inputs_.size() && on_all_inputs_[static_cast<size_t>(w)])
        v.depends_on = all;
      for (int in : v.depends_on) read(in);
    } else {
      // A derivative may need any input.
      for (int in : all) read(in);
    }
  }
  std::sort(reads.begin(), reads.end());
  units_.push_back({std::move(reads), std::move(writes)});
  return static_cast<int>(units_.size()) - 1;
}

std::vector<std::string> declaration_problems(const Block& block) {
  std::vector<std::string> out;
  const auto& vars = block.variables();
  std::vector<int> writers(vars.size(), 0);
  for (size_t u = 0; u < block.units().size(); ++u) {
    const BlockUnit& unit = block.units()[u];
    bool computes_derivatives = false;
    for (int w : unit.writes) {
      if (w < 0 || static_cast<size_t>(w) >= vars.size()) {
        out.push_back("unit " + std::to_string(u) + " writes no variable (" + std::to_string(w) + ")");
        continue;
      }
      ++writers[static_cast<size_t>(w)];
      const BlockVarKind k = vars[static_cast<size_t>(w)].kind;
      if (k != BlockVarKind::Output && k != BlockVarKind::Derivative &&
          k != BlockVarKind::Auxiliary && k != BlockVarKind::Switch)
        out.push_back("unit " + std::to_string(u) + " writes '" + vars[static_cast<size_t>(w)].name +
                      "', which is no output, derivative, switch or auxiliary");
      computes_derivatives = computes_derivatives || k != BlockVarKind::Output;
    }
    for (int w : unit.writes)
      if (computes_derivatives && w >= 0 && static_cast<size_t>(w) < vars.size() &&
          vars[static_cast<size_t>(w)].kind == BlockVarKind::Output &&
          vars[static_cast<size_t>(w)].depends_on.size() < unit.reads.size())
        out.push_back("output '" + vars[static_cast<size_t>(w)].name +
                      "' shares a unit with derivatives or auxiliaries that read more inputs than it "
                      "depends on; give it a unit of its own");
  }
  for (size_t i = 0; i < vars.size(); ++i) {
    const BlockVariable& v = vars[i];
    const bool computed = v.kind == BlockVarKind::Output || v.kind == BlockVarKind::Derivative ||
                          v.kind == BlockVarKind::Switch;
    if (computed && writers[i] == 0) out.push_back("'" + v.name + "' is written by no unit");
    if (writers[i] > 1)
      out.push_back("'" + v.name + "' is written by " + std::to_string(writers[i]) + " units");
    if (v.kind == BlockVarKind::Parameter)
      if (auto problem = check_parameter(block, static_cast<int>(i), v.value))
        out.push_back("the default of " + v.name + " is out of range: " + *problem);
    for (int d : v.depends_on)
      if (d < 0 || static_cast<size_t>(d) >= vars.size() ||
          vars[static_cast<size_t>(d)].kind != BlockVarKind::Input)
        out.push_back("'" + v.name + "' depends on something that is no input");
  }
  return out;
}

}  // namespace clyde::interp
