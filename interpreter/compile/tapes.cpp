// The tapes of a scheduled model: per run (parameters -> derived
// constants), the right-hand side (with the WHEN conditions), the rest of
// the continuous statements, the event program and the WHENs' new values;
// with the block calls they run and the modes the right-hand side locks.
#include "interpreter/compile/model_builder.hpp"

namespace clyde::interp {

void ModelBuilder::compile_tapes() {
  Compiler c(slots_);
  std::vector<int> call_of(m_->statements_.size(), -1);
  for (size_t i = 0; i < m_->statements_.size(); ++i) {
    const Statement& st = m_->statements_[i];
    if (st.ast) continue;
    BlockInstance& bi = m_->blocks_[st.block];
    call_of[i] = static_cast<int>(m_->calls_.size());
    m_->calls_.push_back({bi.block.get(), st.unit, bi.slots.data()});
  }
  auto assign = [&](int i) {
    const Statement& st = m_->statements_[i];
    if (!st.ast) {
      c.call(static_cast<uint32_t>(call_of[i]), st.writes);
      return;
    }
    Compiler::Resolve resolve = [&](const ast::Ref& r) {
      return static_cast<uint32_t>(slot_for(st, r));
    };
    c.assign(st.target, st.ast->value, resolve, static_cast<uint32_t>(i));
  };
  c.begin_initial();
  for (int i : initial_order_) assign(i);

  c.begin(true);
  for (int i : m_->order_)
    if (m_->in_rhs_[i]) assign(i);
  // After every statement they may read: their relations become modes, so
  // the solver locates where a condition becomes true.
  compile_whens(c, true);
  m_->rhs_ = c.finish();

  c.begin(false);
  for (int i : m_->order_)
    if (!m_->in_rhs_[i] && m_->statements_[i].discrete < 0) assign(i);
  m_->rest_ = c.finish();

  // The event program: every statement in global order, one segment per
  // run of statements of the same kind.
  for (size_t k = 0; k < m_->order_.size();) {
    const int d = m_->statements_[m_->order_[k]].discrete;
    c.begin(false);
    while (k < m_->order_.size() && m_->statements_[m_->order_[k]].discrete == d) assign(m_->order_[k++]);
    m_->events_.push_back({d, c.finish()});
  }
  compile_whens(c, false);
  m_->per_run_ = c.take_per_run();
  for (Tape* t : {&m_->per_run_, &m_->rhs_, &m_->rest_}) t->calls = &m_->calls_;
  for (EventSegment& seg : m_->events_) seg.tape.calls = &m_->calls_;
  for (WhenEvent& w : m_->whens_) w.tape.calls = &m_->calls_;
  m_->modes_ = c.modes();
  m_->n_roots_ = c.root_count();
  m_->initial_slots_ = slots_.initial_values();
}

}  // namespace clyde::interp
