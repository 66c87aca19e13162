// The statements of the model: every assignment of every system, each unit
// of work of a native block, and the connections (wiring.cpp decides which
// of those need a statement at all).
#include "interpreter/compile/model_builder.hpp"

namespace clyde::interp {

void ModelBuilder::collect_statements() {
  for (size_t si = 0; si < m_->systems_.size(); ++si) {
    const int s = static_cast<int>(si);
    const CheckedSystem& cs = sys(s);
    if (cs.block) {
      add_block(s);
      continue;
    }
    for (const ast::Assignment* a : cs.initial)
      add_statement(s, a, m_->system_vars_[s][cs.find(a->target.name.key)], true);
    for (const ast::Assignment* a : cs.dynamic)
      add_statement(s, a, m_->system_vars_[s][cs.find(a->target.name.key)], false);
    for (const ast::Assignment* a : cs.connections) connect(s, a);
  }
  alias_plain_connections();
}

void ModelBuilder::add_statement(int s, const ast::Assignment* a, int variable, bool initial) {
  Statement st;
  st.system = s;
  st.ast = a;
  st.variable = variable;
  st.target = m_->variables_[variable].slot;
  st.writes = {st.target};
  st.discrete = discrete_of(s);
  st.initial = initial;
  m_->statements_.push_back(st);
}

// Each unit of a native block is a statement writing several slots.
void ModelBuilder::add_block(int s) {
  const CheckedSystem& cs = sys(s);
  BlockInstance bi;  // its slots are bound once connections have aliased inputs
  bi.block = cs.block;
  bi.system = s;
  const int b = static_cast<int>(m_->blocks_.size());
  m_->blocks_.push_back(std::move(bi));
  const auto& units = cs.block->units();
  for (size_t u = 0; u < units.size(); ++u) {
    Statement st;
    st.system = s;
    st.block = b;
    st.unit = static_cast<int>(u);
    for (int w : units[u].writes) st.writes.push_back(slot_of(s, w));
    st.target = st.writes.empty() ? 0 : st.writes[0];
    st.variable = units[u].writes.empty() ? -1 : m_->system_vars_[s][units[u].writes[0]];
    m_->statements_.push_back(st);
  }
}

void ModelBuilder::bind_block_slots() {
  for (BlockInstance& bi : m_->blocks_) {
    bi.slots.clear();
    for (size_t v = 0; v < sys(bi.system).vars.size(); ++v)
      bi.slots.push_back(slot_of(bi.system, static_cast<int>(v)));
  }
}

}  // namespace clyde::interp
