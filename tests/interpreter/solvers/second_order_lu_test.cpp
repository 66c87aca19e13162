// The Newton systems of second-order models through the half-size Schur
// complement: which rows it eliminates, that it solves what the whole LU
// solves (random matrices of the structure, in any state order, with
// first-order states beside), and that a matrix without the pattern goes to
// the whole LU, also through CVODE's SUNLinearSolver interface.
#include "interpreter/solvers/second_order_lu.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <random>

#include "interpreter/solvers/eigen_dense_solver.hpp"
#include "interpreter/solvers/sundials_integrator.hpp"

namespace clyde::interp {
namespace {

// A mechanical J = [[0, I], [A, B]] of 2 n states with `first_order` more
// states (dense rows and columns), the states then shuffled by `order`
// (order[k] = where state k goes).
Eigen::MatrixXd jacobian(int n, int first_order, std::mt19937& rng,
                         std::vector<int>* order_out = nullptr) {
  const int size = 2 * n + first_order;
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < n; ++i) J(i, n + i) = 1;  // q_i' = v_i
  for (int i = n; i < size; ++i)
    for (int j = 0; j < size; ++j) J(i, j) = 50 * u(rng);
  std::vector<int> order(static_cast<size_t>(size));
  for (int k = 0; k < size; ++k) order[static_cast<size_t>(k)] = k;
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(size, size);
  for (int k = 0; k < size; ++k) P(order[static_cast<size_t>(k)], k) = 1;
  if (order_out) *order_out = order;
  return P * J * P.transpose();
}

Eigen::MatrixXd newton(const Eigen::MatrixXd& J, double gamma) {
  return Eigen::MatrixXd::Identity(J.rows(), J.cols()) - gamma * J;
}

TEST(SecondOrderRows, FindsEachPositionAndItsVelocity) {
  std::mt19937 rng(7);
  std::vector<int> order;
  const SecondOrderRows rows = find_second_order_rows(jacobian(5, 2, rng, &order));
  ASSERT_EQ(rows.rows.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    // Position i went to order[i], its velocity n + i to order[n + i].
    const auto it = std::find(rows.rows.begin(), rows.rows.end(), order[static_cast<size_t>(i)]);
    ASSERT_NE(it, rows.rows.end()) << "position " << i;
    EXPECT_EQ(rows.partners[static_cast<size_t>(it - rows.rows.begin())], order[static_cast<size_t>(5 + i)]);
  }
}

TEST(SecondOrderRows, OfAChainEliminatesEverySecondLink) {
  // x1' = x2, x2' = x3, x3' = x4, x4' = -x1 - x4: x2 is x1's partner and so
  // stays; x3 goes with x4; nothing else has a single coupling left.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 4);
  J(0, 1) = J(1, 2) = J(2, 3) = 1;
  J(3, 0) = J(3, 3) = -1;
  const SecondOrderRows rows = find_second_order_rows(J);
  EXPECT_EQ(rows.rows, (std::vector<int>{0, 2}));
  EXPECT_EQ(rows.partners, (std::vector<int>{1, 3}));
}

TEST(SecondOrderRows, NoneInAFirstOrderSystem) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd J(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) J(i, j) = u(rng);
  EXPECT_TRUE(find_second_order_rows(J).empty());
  // A derivative depending on itself only is first order too, and so is
  // one depending on itself and one other state.
  EXPECT_TRUE(find_second_order_rows(Eigen::MatrixXd::Identity(3, 3)).empty());
  Eigen::Matrix2d two;
  two << -1, 0.5, 0.5, -2;
  EXPECT_TRUE(find_second_order_rows(two).empty());
}

// Relative error of x against the whole LU's solution of m x = b.
double against_whole_lu(const Eigen::MatrixXd& m, SecondOrderLu& lu, const Eigen::VectorXd& b) {
  Eigen::VectorXd x(b.size());
  lu.solve(b.data(), x.data());
  const Eigen::VectorXd whole = m.fullPivLu().solve(b);
  return (x - whole).norm() / whole.norm();
}

TEST(SecondOrderLu, SolvesAsTheWholeLuOnRandomMatricesOfTheStructure) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int cases[][2] = {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {8, 1}, {20, 3}, {65, 0}};
  for (const auto& c : cases)
    for (double gamma : {1e-4, 1e-2, 0.3}) {
      const Eigen::MatrixXd J = jacobian(c[0], c[1], rng), m = newton(J, gamma);
      SecondOrderLu lu;
      long column = 0;
      ASSERT_EQ(lu.factor(J, gamma, column), SecondOrderLu::Status::Ok);
      EXPECT_EQ(lu.rows().rows.size(), static_cast<size_t>(c[0]));
      EXPECT_EQ(lu.structured_factorisations(), 1);
      for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(m.rows(), [&] { return u(rng); });
        EXPECT_LT(against_whole_lu(m, lu, b), 1e-12) << c[0] << " pairs, gamma " << gamma;
      }
    }
}

TEST(SecondOrderLu, SolvesBitForBitAsEigenSolvesTheSchurComplement) {
  // solve() writes out Eigen's product and substitutions (the arm's 3 x 3
  // cost about 800 instructions a solve through Eigen): the same operations
  // in the same order, for the unrolled sizes (1 to 4 pairs) and the
  // general loops (first-order states beside) up to Eigen's panel of 8.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  const int cases[][2] = {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {3, 2}, {5, 3}};
  for (const auto& c : cases) {
    const double gamma = 0.05;
    const Eigen::MatrixXd J = jacobian(c[0], c[1], rng);
    SecondOrderLu lu;
    long column = 0;
    ASSERT_EQ(lu.factor(J, gamma, column), SecondOrderLu::Status::Ok);
    const std::vector<int>&rows = lu.rows().rows, &partners = lu.rows().partners;
    const auto n = J.rows(), k = static_cast<Eigen::Index>(rows.size()), w = n - k;
    std::vector<int> kept, index(static_cast<size_t>(n), -1);
    for (int i = 0; i < n; ++i)
      if (std::find(rows.begin(), rows.end(), i) == rows.end()) {
        index[static_cast<size_t>(i)] = static_cast<int>(kept.size());
        kept.push_back(i);
      }
    // The pieces as factor() forms them, solved by Eigen.
    Eigen::MatrixXd S(w, w), E(w, k);
    Eigen::VectorXd coupling(k);
    for (Eigen::Index cc = 0; cc < w; ++cc) {
      for (Eigen::Index r = 0; r < w; ++r) S(r, cc) = -gamma * J(kept[r], kept[cc]);
      S(cc, cc) += 1;
    }
    for (Eigen::Index e = 0; e < k; ++e) {
      coupling(e) = -gamma * J(rows[e], partners[e]);
      for (Eigen::Index r = 0; r < w; ++r) E(r, e) = -gamma * J(kept[r], rows[e]);
      S.col(index[partners[e]]) -= E.col(e) * coupling(e);
    }
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    Eigen::VectorXd r(w), bp(k);
    for (Eigen::Index i = 0; i < w; ++i) r(i) = b(kept[i]);
    for (Eigen::Index e = 0; e < k; ++e) bp(e) = b(rows[e]);
    r.noalias() -= E * bp;
    const Eigen::VectorXd xw = S.partialPivLu().solve(r);
    Eigen::VectorXd x(n);
    lu.solve(b.data(), x.data());
    for (Eigen::Index i = 0; i < w; ++i) EXPECT_EQ(x(kept[i]), xw(i)) << c[0] << " pairs";
    for (Eigen::Index e = 0; e < k; ++e)
      EXPECT_EQ(x(rows[e]), bp(e) - coupling(e) * xw(index[partners[e]])) << c[0] << " pairs";
  }
}

TEST(SecondOrderLu, SolvesInPlace) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd J = jacobian(4, 1, rng), m = newton(J, 0.05);
  SecondOrderLu lu;
  long column = 0;
  ASSERT_EQ(lu.factor(J, 0.05, column), SecondOrderLu::Status::Ok);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m.rows(), -1, 2);
  const Eigen::VectorXd whole = m.partialPivLu().solve(b);
  lu.solve(b.data(), b.data());
  EXPECT_LT((b - whole).norm() / whole.norm(), 1e-12);
}

TEST(SecondOrderLu, RowsThatLostThePatternAreLookedForAgain) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd J = jacobian(6, 0, rng);
  SecondOrderLu lu;
  long column = 0;
  ASSERT_EQ(lu.factor(J, 0.1, column), SecondOrderLu::Status::Ok);
  EXPECT_EQ(lu.rows().rows.size(), 6u);
  // A position's row gains a second coupling: the other five stay.
  const int p = lu.rows().rows[2];
  int j = 0;
  while (j == lu.rows().partners[2]) ++j;
  J(p, j) = 0.25;
  ASSERT_EQ(lu.factor(J, 0.1, column), SecondOrderLu::Status::Ok);
  EXPECT_EQ(lu.rows().rows.size(), 5u);
  Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(12, [&] { return u(rng); });
  EXPECT_LT(against_whole_lu(newton(J, 0.1), lu, b), 1e-12);
  // Every row coupled: the whole LU.
  const Eigen::MatrixXd dense = Eigen::MatrixXd::NullaryExpr(12, 12, [&] { return u(rng); });
  ASSERT_EQ(lu.factor(dense, 0.1, column), SecondOrderLu::Status::Ok);
  EXPECT_TRUE(lu.rows().empty());
  EXPECT_EQ(lu.whole_factorisations(), 1);
  EXPECT_LT(against_whole_lu(newton(dense, 0.1), lu, b), 1e-12);
  EXPECT_EQ(lu.describe(), "LU of the 7-state Schur complement (5 eliminated); 1 of 3 factorisations whole");
}

TEST(SecondOrderLu, ReportsASingularSchurComplement) {
  // q' = v, v' = a q + b v with 1 - gamma b - gamma^2 a = 0: M is singular.
  const double gamma = 0.5, b = 1;
  const double a = (1 - gamma * b) / (gamma * gamma);
  Eigen::Matrix2d J;
  J << 0, 1, a, b;
  SecondOrderLu lu;
  long column = 0;
  EXPECT_EQ(lu.factor(J, gamma, column), SecondOrderLu::Status::Singular);
  EXPECT_EQ(column, 2);  // the velocity's
}

TEST(EigenDenseSolver, SecondOrderThroughSundials) {
  using namespace sundials;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::MatrixXd J = jacobian(10, 2, rng), m = newton(J, 0.02);
  const int n = static_cast<int>(m.rows());
  Context ctx = make_context();
  Matrix a{SUNDenseMatrix(n, n, ctx.get())};
  Vector x = make_vector(n, ctx.get()), b = make_vector(n, ctx.get());
  LinearSolver solver{make_second_order_solver(n, ctx.get())};
  ASSERT_TRUE(solver);
  // Its matrix holds J; gamma comes apart.
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(a.get()), n, n) = J;
  set_newton_gamma(solver.get(), 0.02);
  Eigen::Map<Eigen::VectorXd> bv(N_VGetArrayPointer(b.get()), n), xv(N_VGetArrayPointer(x.get()), n);
  bv = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
  ASSERT_EQ(SUNLinSolInitialize(solver.get()), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSetup(solver.get(), a.get()), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSolve(solver.get(), a.get(), x.get(), b.get(), 0), SUNLS_SUCCESS);
  const Eigen::VectorXd whole = m.partialPivLu().solve(Eigen::VectorXd(bv));
  EXPECT_LT((xv - whole).norm() / whole.norm(), 1e-12);
  EXPECT_EQ(describe_eigen_dense_solver(solver.get()), "LU of the 12-state Schur complement (10 eliminated)");
  // The plain solver: the whole LU of the matrix it is given, M, and
  // nothing to say.
  LinearSolver plain{make_eigen_dense_solver(n, ctx.get())};
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(a.get()), n, n) = m;
  ASSERT_EQ(SUNLinSolSetup(plain.get(), a.get()), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSolve(plain.get(), a.get(), x.get(), b.get(), 0), SUNLS_SUCCESS);
  EXPECT_LT((xv - whole).norm() / whole.norm(), 1e-12);
  EXPECT_EQ(describe_eigen_dense_solver(plain.get()), "");
}

}  // namespace
}  // namespace clyde::interp
