#include "interpreter/compile/model_builder.hpp"

#include "interpreter/compile/rhs_marking.hpp"
#include "interpreter/compile/schedule.hpp"

namespace clyde::interp {

ModelBuilder::ModelBuilder(std::vector<CheckedSystemPtr> systems, Diagnostics& diags)
    : diags_(diags) {
  m_ = std::make_shared<Model>();
  m_->systems_ = std::move(systems);
}

std::shared_ptr<const Model> ModelBuilder::build() {
  const size_t before = diags_.size();
  unique_system_names();
  if (diags_.size() != before) return nullptr;
  allocate_variables();
  collect_statements();
  collect_whens();
  m_->index_variables();
  unconnected_inputs();
  resolve_reads();
  if (diags_.size() != before) return nullptr;
  std::optional<Schedule> order = schedule(*m_, reads_, diags_);
  if (!order) return nullptr;
  initial_order_ = std::move(order->initial);
  m_->order_ = std::move(order->dynamic);
  collect_block_events();
  // The switching functions are root functions: the right-hand side computes them.
  std::vector<uint32_t> root_reads = when_condition_reads();
  for (const BlockEventVariable& sw : m_->switches_) root_reads.push_back(sw.slot);
  m_->in_rhs_ = mark_rhs(*m_, reads_, root_reads);
  compile_tapes();
  check_whens();
  if (diags_.size() != before) return nullptr;
  describe_io();
  return m_;
}

std::vector<std::string> ModelBuilder::system_names() const {
  std::vector<std::string> out;
  for (const auto& s : m_->systems_) out.push_back(s->name);
  return out;
}

std::shared_ptr<const Model> Model::assemble(std::vector<CheckedSystemPtr> systems,
                                             Diagnostics& diags) {
  ModelBuilder b(std::move(systems), diags);
  return b.build();
}

}  // namespace clyde::interp
