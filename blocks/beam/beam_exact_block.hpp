// The `beam_exact` block (thesis section 4.2): the one-link flexible arm by
// its exact transfer functions. Linear analysis asks analytic() and gets G
// itself; a simulation runs its modal expansion with N flexible modes
// (`beam_exact(N)`, default 8), whose residues come from G.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/beam/beam_block_base.hpp"
#include "blocks/beam/exact_analysis.hpp"

namespace clyde::blocks::beam {

class BeamExactBlock final : public interp::Cloneable<BeamExactBlock, LinearBeamBlock> {
 public:
  explicit BeamExactBlock(int modes);
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args, std::string& error);
  const interp::AnalyticResponse* analytic() const override { return &analysis_; }

 protected:
  std::string on_start(interp::BlockValues& values) override;

 private:
  int modes_;
  ExactAnalysis analysis_;
};

}  // namespace clyde::blocks::beam
