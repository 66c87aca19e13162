// A slot for every variable (the TIME variables of all systems share one),
// and the layout of the continuous state vector and of the discrete systems.
#include "interpreter/compile/model_builder.hpp"

namespace clyde::interp {

// Two systems of one name would make x[sys] ambiguous.
void ModelBuilder::unique_system_names() {
  auto offset = [&](size_t i) { return sys(i).ast ? sys(i).ast->name.offset : 0u; };
  for (size_t i = 0; i < m_->systems_.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (sys(i).key == sys(j).key) {
        diags_.error(sys(i).source, offset(i),
                     "a second system named '" + sys(i).name + "' (the first is " +
                         (sys(j).ast ? "at " + place(*sys(j).source, offset(j))
                                     : sys(j).source->name()) +
                         "); name one of them in syst as NAME=...",
                     static_cast<uint32_t>(sys(i).name.size()));
      }
}

namespace {

Variability initial_variability(VarKind k) {
  switch (k) {
    case VarKind::Parameter: return Variability::Run;
    default: return Variability::Dynamic;
  }
}

}  // namespace

void ModelBuilder::allocate_variables() {
  bool have_time = false;
  m_->system_vars_.resize(m_->systems_.size());
  for (size_t s = 0; s < m_->systems_.size(); ++s) {
    const CheckedSystem& cs = sys(static_cast<int>(s));
    for (size_t v = 0; v < cs.vars.size(); ++v) {
      const Variable& var = cs.vars[v];
      ModelVariable mv;
      mv.name = var.name;
      mv.key = var.key;
      mv.system = static_cast<int>(s);
      mv.var = static_cast<int>(v);
      mv.kind = var.kind;
      mv.output = var.output;
      mv.default_value = var.value.value_or(0.0);
      if (var.kind == VarKind::Time) {
        if (!have_time) {
          m_->time_slot_ = slots_.add(0.0, Variability::Dynamic);
          have_time = true;
        }
        mv.slot = m_->time_slot_;
      } else {
        mv.slot = slots_.add(mv.default_value, initial_variability(var.kind));
      }
      m_->system_vars_[s].push_back(static_cast<int>(m_->variables_.size()));
      m_->variables_.push_back(mv);
    }
  }
  if (!have_time) m_->time_slot_ = slots_.add(0.0, Variability::Dynamic);

  for (size_t s = 0; s < m_->systems_.size(); ++s) {
    const CheckedSystem& cs = sys(static_cast<int>(s));
    if (cs.kind == ast::SystemKind::Continuous) {
      for (int st : cs.states) {
        m_->state_vars_.push_back(m_->system_vars_[s][st]);
        m_->state_slots_.push_back(slot_of(static_cast<int>(s), st));
        m_->derivative_slots_.push_back(slot_of(static_cast<int>(s), cs.vars[st].paired));
      }
    } else if (cs.kind == ast::SystemKind::Discrete) {
      DiscreteSystem d;
      d.system = static_cast<int>(s);
      for (int st : cs.states) {
        m_->discrete_vars_.push_back(m_->system_vars_[s][st]);
        d.states.push_back(slot_of(static_cast<int>(s), st));
        d.next.push_back(slot_of(static_cast<int>(s), cs.vars[st].paired));
      }
      d.tsamp = slot_of(static_cast<int>(s), cs.tsamp_var);
      discrete_index_[s] = static_cast<int>(m_->discrete_.size());
      m_->discrete_.push_back(d);
    }
  }
}

uint32_t ModelBuilder::slot_of(int system, int var) const {
  return m_->variables_[m_->system_vars_[system][var]].slot;
}

int ModelBuilder::discrete_of(int system) const {
  auto it = discrete_index_.find(system);
  return it == discrete_index_.end() ? -1 : it->second;
}

}  // namespace clyde::interp
