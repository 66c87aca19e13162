// WHEN statements in the model: a slot for each condition and each new
// value, the slots the conditions read (the right-hand side must compute
// them, so that the solver can locate the conditions' relations), their
// code, and the one check that needs the compiled model: a condition that
// cannot change during a run.
#include "interpreter/compile/model_builder.hpp"

#include <unordered_map>

namespace clyde::interp {

void ModelBuilder::collect_whens() {
  std::unordered_map<int, int> state_index;  // model variable -> state vector index
  for (size_t i = 0; i < m_->state_vars_.size(); ++i)
    state_index[m_->state_vars_[i]] = static_cast<int>(i);
  for (size_t si = 0; si < m_->systems_.size(); ++si) {
    const int s = static_cast<int>(si);
    const CheckedSystem& cs = sys(s);
    for (const ast::When* w : cs.whens) {
      WhenEvent e;
      e.system = s;
      e.ast = w;
      e.condition = slots_.add(0.0, Variability::Dynamic);
      for (const ast::Reset& r : w->resets) {
        // The checker made every target a STATE of this continuous system.
        const int v = m_->system_vars_[s][cs.find(r.target.name.key)];
        e.resets.push_back({state_index.at(v), v, slots_.add(0.0, Variability::Dynamic)});
      }
      m_->whens_.push_back(std::move(e));
    }
  }
}

std::vector<uint32_t> ModelBuilder::when_condition_reads() {
  std::unordered_map<uint32_t, int> writer;  // slot -> statement
  for (size_t i = 0; i < m_->statements_.size(); ++i)
    if (!m_->statements_[i].initial)
      for (uint32_t w : m_->statements_[i].writes) writer[w] = static_cast<int>(i);
  std::vector<uint32_t> out;
  for (WhenEvent& w : m_->whens_) {
    Statement st;
    st.system = w.system;
    std::vector<uint32_t> work;
    for_each_ref(w.ast->condition, [&](const ast::Ref& r) {
      const int64_t slot = slot_for(st, r);
      if (slot >= 0) work.push_back(static_cast<uint32_t>(slot));
    });
    out.insert(out.end(), work.begin(), work.end());
    // Everything the condition depends on, through the statements.
    std::unordered_map<uint32_t, char> seen;
    while (!work.empty()) {
      const uint32_t slot = work.back();
      work.pop_back();
      if (seen[slot]++) continue;
      if (auto it = writer.find(slot); it != writer.end())
        work.insert(work.end(), reads_[it->second].begin(), reads_[it->second].end());
    }
    for (const WhenReset& r : w.resets)
      if (seen.count(m_->state_slots_[r.state])) w.resets_its_condition = true;
  }
  return out;
}

void ModelBuilder::compile_whens(Compiler& c, bool conditions) {
  for (size_t i = 0; i < m_->whens_.size(); ++i) {
    WhenEvent& w = m_->whens_[i];
    Statement st;
    st.system = w.system;
    Compiler::Resolve resolve = [&](const ast::Ref& r) {
      return static_cast<uint32_t>(slot_for(st, r));
    };
    if (conditions) {
      c.assign(w.condition, w.ast->condition, resolve, 0, static_cast<int>(i));
      continue;
    }
    // Plain evaluation (no modes): the new values are computed once, at the
    // event, from the values there.
    c.begin(false);
    for (size_t k = 0; k < w.resets.size(); ++k)
      c.assign(w.resets[k].value, w.ast->resets[k].value, resolve, 0, static_cast<int>(i));
    w.tape = c.finish();
  }
}

void ModelBuilder::check_whens() {
  for (const WhenEvent& w : m_->whens_) {
    if (slots_.variability(w.condition) == Variability::Dynamic) continue;
    const ast::Expr& c = w.ast->condition;
    auto& e = diags_.error(sys(w.system).source, c.offset,
                           "this WHEN condition cannot change during a run: it depends on no "
                           "state, input or time",
                           c.end - c.offset);
    diags_.note(e, nullptr, 0, "a WHEN fires when its condition becomes true, e.g. 'WHEN h < 0'");
  }
}

}  // namespace clyde::interp
