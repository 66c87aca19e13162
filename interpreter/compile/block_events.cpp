// What the run needs to give native blocks their events: each block's
// switching functions (root functions after the modes'), its discrete
// variables (for event reports), and the order in which things due at one
// sampling instant sample: the model's evaluation order, by the position of
// a block's first unit or a DISCRETE system's first statement.
#include "interpreter/compile/model_builder.hpp"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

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
  order_sampled_blocks();
}

// A sampled block whose inputs depend (through any statements) on another
// sampled block's discrete variables samples after it: a controller after
// the source it reads, though neither's units read the other (a held value
// depends on no input). Otherwise, and within a ring, the evaluation order.
void ModelBuilder::order_sampled_blocks() {
  std::vector<int>& sampled = m_->sampled_blocks_;
  if (sampled.size() < 2) return;
  std::unordered_map<uint32_t, int> writer;  // slot -> statement
  for (size_t i = 0; i < m_->statements_.size(); ++i)
    if (!m_->statements_[i].initial)
      for (uint32_t w : m_->statements_[i].writes) writer[w] = static_cast<int>(i);
  // Per sampled block: the slots its inputs depend on.
  std::vector<std::unordered_set<uint32_t>> reached(sampled.size());
  for (size_t k = 0; k < sampled.size(); ++k) {
    const BlockInstance& bi = m_->blocks_[sampled[k]];
    std::vector<uint32_t> work;
    const auto& vars = bi.block->variables();
    for (size_t v = 0; v < vars.size(); ++v)
      if (vars[v].kind == BlockVarKind::Input) work.push_back(bi.slots[v]);
    while (!work.empty()) {
      const uint32_t slot = work.back();
      work.pop_back();
      if (!reached[k].insert(slot).second) continue;
      if (auto it = writer.find(slot); it != writer.end())
        work.insert(work.end(), reads_[it->second].begin(), reads_[it->second].end());
    }
  }
  auto reads_from = [&](size_t k, size_t j) {  // block k's inputs depend on block j's discretes
    const BlockInstance& bj = m_->blocks_[sampled[j]];
    const auto& vars = bj.block->variables();
    for (size_t v = 0; v < vars.size(); ++v)
      if (vars[v].kind == BlockVarKind::Discrete && reached[k].count(bj.slots[v])) return true;
    return false;
  };
  std::vector<int> out;
  std::vector<char> placed(sampled.size(), 0);
  while (out.size() < sampled.size()) {
    size_t pick = sampled.size();
    for (size_t k = 0; k < sampled.size() && pick == sampled.size(); ++k) {
      if (placed[k]) continue;
      bool ready = true;
      for (size_t j = 0; j < sampled.size() && ready; ++j)
        if (j != k && !placed[j] && reads_from(k, j)) ready = false;
      if (ready) pick = k;
    }
    if (pick == sampled.size())  // a ring: the first left in evaluation order
      pick = static_cast<size_t>(std::find(placed.begin(), placed.end(), 0) - placed.begin());
    placed[pick] = 1;
    out.push_back(sampled[pick]);
  }
  sampled = std::move(out);
}

}  // namespace clyde::interp
