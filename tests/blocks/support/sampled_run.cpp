#include "tests/blocks/support/sampled_run.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace clyde::blocks::test {

using interp::BlockVarKind;

SampledRun::SampledRun(std::unique_ptr<interp::Block> block) : block_(std::move(block)) {
  if (!block_) throw std::invalid_argument("no block");
  const auto& vars = block_->variables();
  slots_.assign(vars.size(), std::nan(""));
  for (size_t i = 0; i < vars.size(); ++i) {
    const BlockVarKind k = vars[i].kind;
    if (k == BlockVarKind::Parameter || k == BlockVarKind::Input || k == BlockVarKind::State ||
        k == BlockVarKind::Discrete)
      slots_[i] = vars[i].value;
    if (k == BlockVarKind::Time) time_ = static_cast<int>(i);
  }
  slot_of_.resize(vars.size());
  std::iota(slot_of_.begin(), slot_of_.end(), 0u);
  values_ = interp::BlockValues(slots_.data(), slot_of_.data());
}

double& SampledRun::at(const std::string& name) {
  const int v = block_->find(name);
  if (v < 0) throw std::invalid_argument("no variable " + name);
  return slots_[static_cast<size_t>(v)];
}

std::string SampledRun::start(double t0) {
  times_.clear();
  if (time_ >= 0) slots_[static_cast<size_t>(time_)] = t0;
  std::string error = block_->start(values_);
  if (!error.empty()) return error;
  next_ = std::numeric_limits<double>::infinity();
  if (block_->sampled()) take_sample(t0);
  return "";
}

void SampledRun::take_sample(double t) {
  if (time_ >= 0) slots_[static_cast<size_t>(time_)] = t;
  times_.push_back(t);
  const double next = block_->sample(t, values_);
  if (!(next > t)) throw std::logic_error("sample at " + std::to_string(t) + " returned no later time");
  next_ = next;
}

void SampledRun::advance_to(double t) {
  while (next_ <= t) take_sample(next_);
  if (time_ >= 0) slots_[static_cast<size_t>(time_)] = t;
  for (size_t u = 0; u < block_->units().size(); ++u) block_->evaluate(static_cast<int>(u), values_);
}

std::unique_ptr<interp::Block> made(const interp::BlockType& type, const std::vector<std::string>& args) {
  std::string error;
  std::unique_ptr<interp::Block> b = type.make(args, error);
  if (!b) throw std::invalid_argument(type.name + ": " + error);
  return b;
}

}  // namespace clyde::blocks::test
