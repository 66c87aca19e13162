// A SUNDIALS dense linear solver that factors with Eigen's blocked,
// vectorised LU. SUNDIALS' own dense solver (SUNLinSol_Dense) is a plain
// triple loop: for a 64-part spring beam (128 states) its factorisations
// took half of a BDF run.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace clyde::interp::sundials {

// For a SUNDenseMatrix of n x n; freed with SUNLinSolFree. Returns nullptr
// when out of memory.
SUNLinearSolver make_eigen_dense_solver(int n, SUNContext ctx);

}  // namespace clyde::interp::sundials
