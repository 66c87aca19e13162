// A sampled block run as the simulator runs one, without a model: slots of
// its own (slot i holds variable i) with parameters, inputs, states and
// discrete variables at their declared values, Block::start, a sample at the
// start time, then every sample at the time the last one returned. What the
// source and controller tests need to check values at and between edges.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::test {

class SampledRun {
 public:
  explicit SampledRun(std::unique_ptr<interp::Block> block);

  interp::Block& block() { return *block_; }
  double& at(const std::string& name);  // any variable by name
  interp::BlockValues& values() { return values_; }

  // Block::start ("" or its error), then the first sample at t0 (for a
  // sampled block).
  std::string start(double t0);
  // Takes every sample due up to and including t, in order, then sets the
  // time to t and evaluates every unit: the block's values at t.
  void advance_to(double t);
  double next_sample() const { return next_; }
  // Every instant sampled since start, in order.
  const std::vector<double>& sample_times() const { return times_; }

 private:
  void take_sample(double t);

  std::unique_ptr<interp::Block> block_;
  std::vector<double> slots_;
  std::vector<uint32_t> slot_of_;
  interp::BlockValues values_{nullptr, nullptr};
  int time_ = -1;
  double next_ = 0;
  std::vector<double> times_;
};

// The block `type` makes of `args`; throws (failing the test) with the
// factory's error when it makes none.
std::unique_ptr<interp::Block> made(const interp::BlockType& type, const std::vector<std::string>& args = {});

}  // namespace clyde::blocks::test
