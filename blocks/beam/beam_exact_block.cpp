#include "blocks/beam/beam_exact_block.hpp"

namespace clyde::blocks::beam {

BeamExactBlock::BeamExactBlock(int modes) : modes_(modes), analysis_(-1, {}) {
  outputs_[0] = declare_output({.name = "theta", .unit = "rad", .doc = "hub angle",
                                .depends_on = interp::no_inputs()});
  states_.push_back(declare_state({.name = "q0", .unit = "rad", .doc = "the rigid body's angle",
                                   .derivative = "dq0", .output = false}));
  states_.push_back(declare_state({.name = "qd0", .unit = "rad/s", .doc = "the rigid body's rate",
                                   .derivative = "dqd0", .output = false}));
  for (int k = 1; k <= modes; ++k) {
    const std::string i = std::to_string(k);
    states_.push_back(declare_state({.name = "q" + i, .doc = "modal coordinate of flexible mode k",
                                     .derivative = "dq" + i, .output = false}));
    states_.push_back(declare_state({.name = "qd" + i, .unit = "1/s",
                                     .doc = "rate of modal coordinate k", .derivative = "dqd" + i,
                                     .output = false}));
  }
  finish();
  analysis_ = ExactAnalysis(tau_, outputs_);
}

std::string BeamExactBlock::on_start(interp::BlockValues& values) {
  BeamParameters p;
  if (std::string problem = read(values, p); !problem.empty()) return problem;
  analysis_.set(p);
  interp::StateSpace ss = analysis_.modal_realisation(modes_);
  set_realisation(std::move(ss.A), ss.B.col(0), std::move(ss.C));
  return "";
}

std::unique_ptr<interp::Block> BeamExactBlock::make(const std::vector<std::string>& args,
                                                    std::string& error) {
  int modes = 0;
  if (!parse_modes(args, 8, modes, error)) return nullptr;
  return std::make_unique<BeamExactBlock>(modes);
}

}  // namespace clyde::blocks::beam
