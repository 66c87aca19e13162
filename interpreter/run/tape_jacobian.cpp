#include "interpreter/run/tape_jacobian.hpp"

#include <algorithm>

#include "interpreter/system/block.hpp"

namespace clyde::interp {

void TapeJacobian::directional(const double* slots, const double* modes,
                               const std::vector<std::vector<uint32_t>>& groups,
                               std::span<const uint32_t> rows, Tapes tapes,
                               Eigen::MatrixXd& out) {
  const size_t n_slots = m_.slot_count();
  out.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(groups.size()));
  calls_.clear();
  for (size_t first = 0; first < groups.size(); first += kDualWidth) {
    const size_t width = std::min<size_t>(kDualWidth, groups.size() - first);
    s_.resize(n_slots);
    for (size_t i = 0; i < n_slots; ++i) s_[i] = DualValue(slots[i]);
    for (size_t k = 0; k < width; ++k)
      for (uint32_t slot : groups[first + k]) s_[slot].d[k] = 1;
    if (tapes.per_run) run_dual(m_.per_run(), s_.data(), modes, calls_);
    if (tapes.rhs) run_dual(m_.rhs(), s_.data(), modes, calls_);
    if (tapes.rest) run_dual(m_.rest(), s_.data(), modes, calls_);
    for (size_t r = 0; r < rows.size(); ++r)
      for (size_t k = 0; k < width; ++k)
        out(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(first + k)) = s_[rows[r]].d[k];
  }
}

void add_differenced_blocks(const Model& m, const CallDerivatives& calls, std::vector<int>& blocks) {
  for (int c : calls.differenced()) {
    const Block* b = m.calls()[static_cast<size_t>(c)].block;
    for (size_t i = 0; i < m.blocks().size(); ++i)
      if (m.blocks()[i].block.get() == b &&
          std::find(blocks.begin(), blocks.end(), static_cast<int>(i)) == blocks.end())
        blocks.push_back(static_cast<int>(i));
  }
  std::sort(blocks.begin(), blocks.end());
}

std::vector<int> TapeJacobian::differenced_blocks() const {
  std::vector<int> blocks;
  add_differenced_blocks(m_, calls_, blocks);
  return blocks;
}

namespace {

// A set of state indices, one bit each.
class StateSet {
 public:
  explicit StateSet(size_t words = 0) : w_(words, 0) {}
  void add(size_t i) { w_[i / 64] |= uint64_t{1} << (i % 64); }
  void unite(const StateSet& o) {
    for (size_t k = 0; k < w_.size(); ++k) w_[k] |= o.w_[k];
  }
  void clear() { std::fill(w_.begin(), w_.end(), 0); }
  template <typename F>
  void each(F f) const {
    for (size_t k = 0; k < w_.size(); ++k)
      for (uint64_t b = w_[k]; b; b &= b - 1) f(k * 64 + static_cast<size_t>(__builtin_ctzll(b)));
  }

 private:
  std::vector<uint64_t> w_;
};

// Whether the result of `op` moves with its operands: relations, logic,
// floor and sign are piecewise constant.
bool differentiable(Op op) {
  switch (op_info(op).plain) {
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::And: case Op::Or: case Op::Not: case Op::Floor: case Op::Sign:
      return false;
    default: return true;
  }
}

}  // namespace

Band rhs_band(const Model& m) {
  const std::vector<uint32_t>& states = m.state_slots();
  const size_t n = states.size(), words = (n + 63) / 64;
  std::vector<StateSet> dep(m.slot_count(), StateSet(words));
  for (size_t i = 0; i < n; ++i) dep[states[i]].add(i);
  StateSet acc(words);
  for (const Instr& in : m.rhs().code) {
    acc.clear();
    if (in.op == Op::Call) {
      const BlockCall& call = (*m.rhs().calls)[in.c];
      const BlockUnit& unit = call.block->units()[static_cast<size_t>(call.unit)];
      const size_t nv = call.block->variables().size();
      for (size_t v = 0; v < nv; ++v)
        if (std::find(unit.writes.begin(), unit.writes.end(), static_cast<int>(v)) ==
            unit.writes.end())
          acc.unite(dep[call.slots[v]]);
      for (int w : unit.writes) dep[call.slots[static_cast<size_t>(w)]] = acc;
      continue;
    }
    const int operands = in.op == Op::SinCos ? 1 : op_operands(in.op);
    if (differentiable(in.op)) {
      // A selection's condition does not move its result.
      if (op_info(in.op).plain != Op::Select && operands >= 1) acc.unite(dep[in.a]);
      if (operands >= 2) acc.unite(dep[in.b]);
      if (operands >= 3 && !is_locked(in.op)) acc.unite(dep[in.c]);
    }
    dep[in.dst] = acc;
    if (in.op == Op::SinCos) dep[in.c] = acc;
  }
  Band band;
  const std::vector<uint32_t>& ders = m.derivative_slots();
  for (size_t i = 0; i < ders.size(); ++i)
    dep[ders[i]].each([&](size_t j) {
      const int d = static_cast<int>(i) - static_cast<int>(j);
      band.lower = std::max(band.lower, d);
      band.upper = std::max(band.upper, -d);
    });
  return band;
}

}  // namespace clyde::interp
