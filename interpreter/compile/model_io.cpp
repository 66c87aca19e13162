// Model::io(): the states, free inputs and outputs of the whole model, once
// the wiring has said which inputs are connected.
#include "interpreter/compile/model_builder.hpp"

namespace clyde::interp {

void ModelBuilder::describe_io() {
  ModelIo& io = m_->io_;
  io.states = m_->state_vars_;
  for (size_t v = 0; v < m_->variables_.size(); ++v) {
    const ModelVariable& mv = m_->variables_[v];
    if (mv.settable_by_par()) io.inputs.push_back(static_cast<int>(v));
    if (mv.output) io.outputs.push_back(static_cast<int>(v));
  }
}

}  // namespace clyde::interp
