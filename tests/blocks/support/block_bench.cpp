#include "tests/blocks/support/block_bench.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace clyde::blocks::test {

using interp::BlockVarKind;

BlockBench::BlockBench(std::unique_ptr<interp::Block> block) : block_(std::move(block)) {
  if (!block_) throw std::invalid_argument("no block");
  const auto& vars = block_->variables();
  slots_.assign(vars.size(), std::nan(""));
  for (size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].kind == BlockVarKind::Parameter || vars[i].kind == BlockVarKind::Input ||
        vars[i].kind == BlockVarKind::State)
      slots_[i] = vars[i].value;
    if (vars[i].kind == BlockVarKind::State) states_.push_back(static_cast<int>(i));
  }
  slot_of_.resize(vars.size());
  std::iota(slot_of_.begin(), slot_of_.end(), 0u);
  values_ = interp::BlockValues(slots_.data(), slot_of_.data());
}

double& BlockBench::at(const std::string& name) {
  const int v = block_->find(name);
  if (v < 0) throw std::invalid_argument("no variable " + name);
  return slots_[static_cast<size_t>(v)];
}

std::string BlockBench::start() { return block_->start(values_); }

Eigen::VectorXd BlockBench::states() const {
  Eigen::VectorXd x(static_cast<Eigen::Index>(states_.size()));
  for (size_t i = 0; i < states_.size(); ++i) x(static_cast<Eigen::Index>(i)) = slots_[static_cast<size_t>(states_[i])];
  return x;
}

void BlockBench::set_states(const Eigen::VectorXd& x) {
  for (size_t i = 0; i < states_.size(); ++i) slots_[static_cast<size_t>(states_[i])] = x(static_cast<Eigen::Index>(i));
}

void BlockBench::evaluate_all() {
  for (size_t u = 0; u < block_->units().size(); ++u) block_->evaluate(static_cast<int>(u), values_);
}

Eigen::VectorXd BlockBench::derivatives(const Eigen::VectorXd& x) {
  set_states(x);
  evaluate_all();
  Eigen::VectorXd d(x.size());
  const auto& vars = block_->variables();
  for (size_t i = 0; i < states_.size(); ++i)
    d(static_cast<Eigen::Index>(i)) = slots_[static_cast<size_t>(vars[static_cast<size_t>(states_[i])].paired)];
  return d;
}

void rk4_step(BlockBench& bench, Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd k1 = bench.derivatives(x);
  const Eigen::VectorXd k2 = bench.derivatives(x + 0.5 * h * k1);
  const Eigen::VectorXd k3 = bench.derivatives(x + 0.5 * h * k2);
  const Eigen::VectorXd k4 = bench.derivatives(x + h * k3);
  x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  bench.set_states(x);
}

}  // namespace clyde::blocks::test
