// A native block's own Jacobian (Block::jacobian) against a careful
// difference of its evaluate(): for every unit, the columns of its states
// and inputs (what the solver and linearize differentiate), at the values
// in a bench.
#pragma once

#include <Eigen/Dense>

#include "tests/blocks/support/block_bench.hpp"

namespace clyde::blocks::test {

struct JacobianComparison {
  bool own = false;              // the block gave a Jacobian for every unit
  Eigen::MatrixXd exact, stencil;  // per unit stacked: rows the writes, columns the variables
  // The largest |exact - stencil| of a row relative to the row's largest
  // |stencil| entry (1 where that is 0), the worst over the rows.
  double worst = 0;
};

// The five-point stencil (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h with
// h = 2e-4 max(|x|, 1): truncation O(h^4) (at 1e-3 it reached 1e-8 of the
// three-link arm's rows at 2 rad/s), rounding about eps/h = 1e-12 of the
// row's scale times the conditioning of the block's own solve.
JacobianComparison compare_jacobian(BlockBench& bench);

// The worst relative row error of `exact` against `stencil` as above.
double worst_row_error(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& stencil);

}  // namespace clyde::blocks::test
