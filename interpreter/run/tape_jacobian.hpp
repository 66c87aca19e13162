// The engine of the model's Jacobians: the tapes run over dual numbers with
// chosen slots seeded, giving the derivatives of any computed slot along
// those directions. model_jacobian() (jacobian.hpp) and the implicit
// solvers' Newton matrices (ModelOde::jacobian) are built on it. One object
// keeps its buffers between calls, so a solver's repeated Jacobians do not
// allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "interpreter/compile/dual_tape.hpp"
#include "interpreter/compile/model.hpp"

namespace clyde::interp {

class TapeJacobian {
 public:
  // `newton`: block units without a Jacobian of their own are differenced
  // one-sided (CallDerivatives), enough for a Newton matrix at half the cost.
  explicit TapeJacobian(const Model& m, bool newton = false) : m_(m), calls_(newton) {}

  // Which tapes a pass runs, in this order.
  struct Tapes {
    bool per_run = false;  // parameters -> derived constants
    bool rhs = true;
    bool rest = false;
  };

  // out(r, g) = the derivative of slots[rows[r]] along direction g, which
  // moves every slot of groups[g] by 1 (a group of one slot is a column of
  // the Jacobian; several, whose rows do not overlap, are a compressed
  // column). At the point held in `slots`, modes locked at `modes`;
  // `slots` is only read.
  void directional(const double* slots, const double* modes,
                   const std::vector<std::vector<uint32_t>>& groups,
                   std::span<const uint32_t> rows, Tapes tapes, Eigen::MatrixXd& out);

  // What the block calls of the last directional() needed.
  const CallDerivatives& calls() const { return calls_; }
  // The blocks (indices into Model::blocks()) whose units were differenced.
  std::vector<int> differenced_blocks() const;

 private:
  const Model& m_;
  std::vector<DualValue> s_;
  CallDerivatives calls_;
};

// Adds to `blocks` (sorted, each once) the blocks (indices into
// m.blocks()) whose units `calls` differenced.
void add_differenced_blocks(const Model& m, const CallDerivatives& calls, std::vector<int>& blocks);

// The half-bandwidths (lower, upper) of df/dy for the right-hand-side tape,
// from its dependencies: which state each slot depends on, propagated
// through every instruction (a block unit's writes depend on all its
// variables; a relation, floor or sign on nothing). Conservative: an entry
// counted may be zero at some point, never the other way round.
struct Band {
  int lower = 0, upper = 0;
};
Band rhs_band(const Model& m);

}  // namespace clyde::interp
