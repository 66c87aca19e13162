// What `linearize` leaves for `disp linear`, `poles`, `zeros`, `bode`,
// `step` and `impulse`: the linear model between the chosen inputs and
// outputs and, when that channel is a native block's own inputs to its own
// outputs and the block knows its transfer function (Block::analytic), which
// block, so that those commands answer from G(s) itself.
#pragma once

#include <string>
#include <vector>

#include "interpreter/analysis/linear_model.hpp"
#include "interpreter/compile/model.hpp"

namespace clyde::interp {

struct LinearAnalysis {
  const Model* model = nullptr;  // made for (compared, never dereferenced after a load)
  LinearModel linear;
  std::vector<int> inputs, outputs;  // model variables, as the columns of B and rows of C
  // How the channel was chosen, as `linearize` reports it:
  // "inputs u (the unconnected inputs), outputs y (the OUTPUT variables)".
  std::string chosen;
  // The block answering from its transfer function, or -1: an index into
  // Model::blocks(), with the channel's inputs and outputs as indices into
  // its AnalyticResponse's inputs() and outputs().
  int analytic_block = -1;
  std::vector<int> analytic_inputs, analytic_outputs;
};

}  // namespace clyde::interp
