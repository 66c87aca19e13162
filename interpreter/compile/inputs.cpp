// The inputs nothing connects: one with a default becomes a free input
// (ModelVariable::free_input), fixed for a run like a parameter, so that a
// system can be tried on its own; one without is an error.
#include "interpreter/compile/model_builder.hpp"

namespace clyde::interp {

void ModelBuilder::unconnected_inputs() {
  for (size_t i = 0; i < m_->variables_.size(); ++i) {
    ModelVariable& mv = m_->variables_[i];
    if (!mv.free_input()) continue;
    const CheckedSystem& cs = sys(mv.system);
    const Variable& var = cs.vars[mv.var];
    if (var.value) {
      slots_.variability(mv.slot) = Variability::Run;
      continue;
    }
    auto& e = diags_.error(cs.source, var.offset,
                           "the input '" + mv.name + "' of " + cs.kind_text() +
                               " is not connected and has no default",
                           static_cast<uint32_t>(mv.name.size()));
    diags_.note(e, nullptr, 0,
                "connect it in a CONNECTING SYSTEM ('" + mv.name + "[" + cs.name +
                    "] = ...') or give it a default ('" + mv.name + ": 0')");
  }
}

}  // namespace clyde::interp
