// A native block over slots of its own (slot i holds variable i), its
// parameters and inputs at their defaults, and its states as one vector for
// an integrator: what the beam tests need to run a block without a model.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::test {

class BlockBench {
 public:
  explicit BlockBench(std::unique_ptr<interp::Block> block);

  interp::Block& block() { return *block_; }
  double& at(const std::string& name);  // any variable by name
  // Block::start: the range checks and on_start; "" or the error.
  std::string start();
  // The states in declaration order, and their derivatives there.
  Eigen::VectorXd states() const;
  void set_states(const Eigen::VectorXd& x);
  Eigen::VectorXd derivatives(const Eigen::VectorXd& x);
  // Evaluates every unit (outputs and derivatives at the current states).
  void evaluate_all();
  // The slots as the block sees them (slot i holds variable i).
  interp::BlockValues& values() { return values_; }
  std::vector<double>& slots() { return slots_; }

 private:
  std::unique_ptr<interp::Block> block_;
  std::vector<double> slots_;
  std::vector<uint32_t> slot_of_;
  interp::BlockValues values_{nullptr, nullptr};
  std::vector<int> states_;
};

// One classical Runge-Kutta step of x' = bench.derivatives(x).
void rk4_step(BlockBench& bench, Eigen::VectorXd& x, double h);

}  // namespace clyde::blocks::test
