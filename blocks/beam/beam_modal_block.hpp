// The `beam_modal` block (thesis section 4.3): the one-link flexible arm
// with N cantilever modes in the rotating frame (eqs. 4-19..4-30),
// `beam_modal(N)`, default 8 (the thesis's Figs. 4.17-4.18).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/beam/beam_block_base.hpp"

namespace clyde::blocks::beam {

class BeamModalBlock final : public interp::Cloneable<BeamModalBlock, LinearBeamBlock> {
 public:
  explicit BeamModalBlock(int modes);
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args, std::string& error);

 protected:
  std::string on_start(interp::BlockValues& values) override;

 private:
  int modes_;
};

}  // namespace clyde::blocks::beam
