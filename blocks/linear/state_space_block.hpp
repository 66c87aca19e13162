// A linear block x' = A x + B u, y = C x + D u with fixed matrices: what
// the `tf` and `ss` blocks make. Inputs u (u1, u2, ... for several),
// outputs y (y1, ...), states x1, x2, ... starting at 0; an output depends
// directly on the inputs its row of D does not leave at zero.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

class StateSpaceBlock final : public interp::Cloneable<StateSpaceBlock> {
 public:
  // The matrices must fit (A n x n, B n x m, C p x n, D p x m, m and p >= 1).
  explicit StateSpaceBlock(interp::StateSpace ss);
  void evaluate(int unit, interp::BlockValues& values) override;
  // Exact: the rows of A and B, or of C and D (linearisation then gives the
  // matrices back without a difference step).
  bool jacobian(int unit, interp::BlockValues& values, Eigen::MatrixXd& d) override;
  const interp::StateSpace& matrices() const { return ss_; }

 private:
  interp::StateSpace ss_;
  std::vector<int> u_, y_, x_, dx_;
  int derivatives_unit_ = -1;
  std::vector<int> output_unit_;  // per output
};

// Why the matrices do not fit together, or "".
std::string state_space_problem(const interp::StateSpace& ss);

}  // namespace clyde::blocks
