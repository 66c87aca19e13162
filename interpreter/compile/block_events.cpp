// What the run needs to give native blocks their events: each block's
// switching functions (root functions after the modes'), its discrete
// variables (for event reports), and the order in which things due at one
// sampling instant sample: the model's evaluation order, by the position of
// a block's first unit or a DISCRETE system's first statement.
#include "interpreter/compile/model_builder.hpp"

#include <algorithm>

#include "interpreter/system/block.hpp"

namespace clyde::interp {

void ModelBuilder::collect_block_events() {
  const size_t none = m_->order_.size();
  m_->block_position_.assign(m_->blocks_.size(), none);
  m_->discrete_position_.assign(m_->discrete_.size(), none);
  for (size_t k = 0; k < m_->order_.size(); ++k) {
    const Statement& st = m_->statements_[m_->order_[k]];
    if (st.block >= 0 && m_->block_position_[st.block] == none) m_->block_position_[st.block] = k;
    if (st.discrete >= 0 && m_->discrete_position_[st.discrete] == none)
      m_->discrete_position_[st.discrete] = k;
  }
  for (size_t b = 0; b < m_->blocks_.size(); ++b) {
    BlockInstance& bi = m_->blocks_[b];
    const auto& vars = bi.block->variables();
    for (size_t v = 0; v < vars.size(); ++v) {
      const BlockVarKind k = vars[v].kind;
      if (k != BlockVarKind::Switch && k != BlockVarKind::Discrete) continue;
      BlockEventVariable e{static_cast<int>(b), static_cast<int>(v),
                           m_->system_vars_[bi.system][v], bi.slots[v]};
      (k == BlockVarKind::Switch ? m_->switches_ : m_->block_discretes_).push_back(e);
      bi.has_events = true;
    }
    if (bi.block->sampled()) {
      m_->sampled_blocks_.push_back(static_cast<int>(b));
      bi.has_events = true;
    }
    m_->any_block_events_ = m_->any_block_events_ || bi.has_events;
  }
  std::stable_sort(m_->sampled_blocks_.begin(), m_->sampled_blocks_.end(),
                   [&](int a, int b) { return m_->block_position_[a] < m_->block_position_[b]; });
}

}  // namespace clyde::interp
