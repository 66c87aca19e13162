// The Eigen LU behind CVODE's Newton iterations: it solves what it factors,
// and reports a singular matrix as SUNDIALS' recoverable failure.
#include "interpreter/solvers/eigen_dense_solver.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "interpreter/solvers/sundials_integrator.hpp"

namespace clyde::interp::sundials {
namespace {

struct Dense3 : ::testing::Test {
  Context ctx = make_context();
  Matrix a{SUNDenseMatrix(3, 3, ctx.get())};
  Vector x = make_vector(3, ctx.get()), b = make_vector(3, ctx.get());
  LinearSolver solver{make_eigen_dense_solver(3, ctx.get())};

  void fill(const double (&rows)[3][3]) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) SM_ELEMENT_D(a.get(), i, j) = rows[i][j];
  }
};

TEST_F(Dense3, SolvesWhatItFactors) {
  ASSERT_TRUE(solver);
  EXPECT_EQ(SUNLinSolGetType(solver.get()), SUNLINEARSOLVER_DIRECT);
  ASSERT_EQ(SUNLinSolInitialize(solver.get()), SUNLS_SUCCESS);
  // Needs a row exchange (a zero first pivot); the solution is (1, -2, 3).
  fill({{0, 2, 1}, {4, 1, -1}, {2, -3, 5}});
  ASSERT_EQ(SUNLinSolSetup(solver.get(), a.get()), SUNLS_SUCCESS);
  const double expected[3] = {1, -2, 3};
  double* bv = N_VGetArrayPointer(b.get());
  bv[0] = 0 * 1 + 2 * -2 + 1 * 3;
  bv[1] = 4 * 1 + 1 * -2 - 1 * 3;
  bv[2] = 2 * 1 - 3 * -2 + 5 * 3;
  ASSERT_EQ(SUNLinSolSolve(solver.get(), a.get(), x.get(), b.get(), 0), SUNLS_SUCCESS);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(N_VGetArrayPointer(x.get())[i], expected[i], 1e-14);
  EXPECT_EQ(SUNLinSolLastFlag(solver.get()), SUNLS_SUCCESS);
}

TEST_F(Dense3, ReportsASingularMatrixAsRecoverable) {
  ASSERT_TRUE(solver);
  ASSERT_EQ(SUNLinSolInitialize(solver.get()), SUNLS_SUCCESS);
  fill({{1, 2, 3}, {2, 4, 6}, {0, 0, 0}});  // rank 1: the second pivot is zero
  EXPECT_EQ(SUNLinSolSetup(solver.get(), a.get()), SUNLS_LUFACT_FAIL);
  EXPECT_GT(SUNLinSolLastFlag(solver.get()), 0);
}

}  // namespace
}  // namespace clyde::interp::sundials
