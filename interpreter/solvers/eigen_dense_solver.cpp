#include "interpreter/solvers/eigen_dense_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <new>

#include "interpreter/solvers/second_order_lu.hpp"

namespace clyde::interp::sundials {

namespace {

struct Content {
  Content(int n, bool second_order) : lu(second_order ? 0 : n), second_order(second_order) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // when !second_order
  SecondOrderLu structured;                 // when second_order
  bool second_order;
  double gamma = 0;  // of the next setup, when second_order
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

Eigen::Map<Eigen::MatrixXd> dense(SUNMatrix a) {  // SUNDIALS stores by column, as Eigen
  return {SUNDenseMatrix_Data(a), SUNDenseMatrix_Rows(a), SUNDenseMatrix_Columns(a)};
}

Eigen::Map<Eigen::VectorXd> vector(N_Vector v) {
  return {N_VGetArrayPointer(v), N_VGetLength_Serial(v)};
}

SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) {
  content(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content& c = content(s);
  c.last_flag = SUNLS_SUCCESS;
  if (c.second_order) {
    long column = 0;
    if (c.structured.factor(dense(a), c.gamma, column) == SecondOrderLu::Status::Ok)
      return SUNLS_SUCCESS;
    c.last_flag = column;
    return SUNLS_LUFACT_FAIL;
  }
  c.lu.compute(dense(a));
  // A zero pivot is a singular matrix: recoverable, the integrator retries
  // with a smaller step (SUNDIALS reports the column, from 1).
  const auto u = c.lu.matrixLU().diagonal();
  c.last_flag = SUNLS_SUCCESS;
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    if (u(j) == 0) {
      c.last_flag = j + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, double) {
  Content& c = content(s);
  if (c.second_order)
    c.structured.solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  else
    vector(x) = c.lu.solve(vector(b));
  content(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver s) { return content(s).last_flag; }

int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

static SUNLinearSolver make_solver(int n, SUNContext ctx, bool second_order) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->content = new (std::nothrow) Content(n, second_order);
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  s->ops->gettype = type;
  s->ops->getid = id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  return s;
}

SUNLinearSolver make_eigen_dense_solver(int n, SUNContext ctx) { return make_solver(n, ctx, false); }

SUNLinearSolver make_second_order_solver(int n, SUNContext ctx) { return make_solver(n, ctx, true); }

void set_newton_gamma(SUNLinearSolver s, double gamma) { content(s).gamma = gamma; }

std::string describe_eigen_dense_solver(SUNLinearSolver s) {
  const Content& c = content(s);
  return c.second_order ? c.structured.describe() : "";
}

}  // namespace clyde::interp::sundials
