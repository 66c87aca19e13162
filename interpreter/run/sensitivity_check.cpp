#include "interpreter/run/sensitivity_check.hpp"

#include "interpreter/system/block.hpp"

namespace clyde::interp {
namespace {

std::string block_name(const Model& m, const BlockInstance& b) {
  return m.systems()[static_cast<size_t>(b.system)]->name;
}

// Which slots the parameters reach through the per-run, right-hand-side
// and output tapes, in that order (a block unit's writes reach where any of
// its variables is reached).
std::vector<char> reached(const Model& m, const std::vector<int>& parameters) {
  std::vector<char> dep(m.slot_count(), 0);
  for (int v : parameters) dep[m.variables()[static_cast<size_t>(v)].slot] = 1;
  for (const Tape* tape : {&m.per_run(), &m.rhs(), &m.rest()})
    for (const Instr& in : tape->code) {
      if (in.op == Op::Call) {
        const BlockCall& call = (*tape->calls)[in.c];
        const BlockUnit& unit = call.block->units()[static_cast<size_t>(call.unit)];
        char any = 0;
        for (size_t k = 0; k < call.block->variables().size(); ++k) any |= dep[call.slots[k]];
        for (int w : unit.writes) dep[call.slots[static_cast<size_t>(w)]] |= any;
        continue;
      }
      const int operands = in.op == Op::SinCos ? 1 : op_operands(in.op);
      char any = 0;
      if (operands >= 1) any |= dep[in.a];
      if (operands >= 2) any |= dep[in.b];
      if (operands >= 3 && !is_locked(in.op)) any |= dep[in.c];
      dep[in.dst] = any;
      if (in.op == Op::SinCos) dep[in.c] = any;
    }
  return dep;
}

}  // namespace

std::optional<std::string> sensitivity_obstacle(const Model& m, const std::vector<int>& parameters) {
  if (m.state_slots().empty()) return "the model has no continuous states";
  std::vector<std::string> why;
  for (const DiscreteSystem& d : m.discrete())
    why.push_back(m.systems()[static_cast<size_t>(d.system)]->kind_text() + " samples (its values jump at its samples)");
  for (int b : m.sampled_blocks())
    why.push_back("block " + block_name(m, m.blocks()[static_cast<size_t>(b)]) +
                  " samples (its outputs jump at its samples)");
  for (const BlockInstance& b : m.blocks())
    if (b.has_events && !b.block->sampled())
      why.push_back("block " + block_name(m, b) + " has events (the sensitivities would jump at them)");
  if (!m.whens().empty()) why.push_back(m.when_description(0) + " resets states (the sensitivities would jump there)");
  // A WHEN's condition is a mode too: the switches beyond the WHENs'.
  for (size_t i = 0; i < m.modes().size(); ++i)
    if (m.modes()[i].when < 0) {
      why.push_back(m.mode_description(static_cast<int>(i)) + " switches (the sensitivities would jump where it does)");
      break;
    }
  if (why.empty()) {
    const std::vector<char> dep = reached(m, parameters);
    for (const BlockInstance& b : m.blocks()) {
      const std::vector<BlockVariable>& vars = b.block->variables();
      for (size_t k = 0; k < vars.size(); ++k)
        if (vars[k].kind == BlockVarKind::Parameter && dep[b.slots[k]])
          why.push_back("parameter " + vars[k].name + " of block " + block_name(m, b) +
                        " is a native block's (it derives its constants itself, which the tapes' AD does not see)");
    }
  }
  if (why.empty()) return std::nullopt;
  // The first few: enough to say what would have to change.
  constexpr size_t kShown = 3;
  std::string text;
  for (size_t k = 0; k < why.size() && k < kShown; ++k) text += (k ? " and " : "") + why[k];
  if (why.size() > kShown) text += " and " + std::to_string(why.size() - kShown) + " more";
  return text;
}

}  // namespace clyde::interp
