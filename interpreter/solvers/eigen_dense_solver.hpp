// A SUNDIALS dense linear solver that factors with Eigen's blocked,
// vectorised LU. SUNDIALS' own dense solver (SUNLinSol_Dense) is a plain
// triple loop: for a 64-part spring beam (128 states) its factorisations
// took half of a BDF run. It can also solve a mechanical model's Newton
// systems through a half-size matrix (second_order_lu.hpp).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <string>

namespace clyde::interp::sundials {

// For a SUNDenseMatrix of n x n; freed with SUNLinSolFree. Returns nullptr
// when out of memory.
SUNLinearSolver make_eigen_dense_solver(int n, SUNContext ctx);

// The same for the Newton matrix of a second-order system: its matrix holds
// df/dy itself (not I - gamma J: CVODE is given a linear-system function
// that only evaluates J, sparing its copy of J and the n^2 update of
// I - gamma J at every setup), with gamma given before each setup by
// set_newton_gamma. The states whose derivative depends on one other state
// only (a position's is its velocity) are eliminated and the rest factored
// as their Schur complement (second_order_lu.hpp), half the size for a
// mechanical model; without such states, the whole LU of I - gamma J.
SUNLinearSolver make_second_order_solver(int n, SUNContext ctx);
void set_newton_gamma(SUNLinearSolver s, double gamma);

// For `disp solver`: "" when every factorisation was the whole LU, else
// what SecondOrderLu::describe() says.
std::string describe_eigen_dense_solver(SUNLinearSolver s);

}  // namespace clyde::interp::sundials
