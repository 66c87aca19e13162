#include "interpreter/analysis/poles.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "interpreter/analysis/complex_list.hpp"

namespace clyde::interp {

namespace {

// D^-1 A D for a diagonal D of powers of two that brings each row's and
// column's off-diagonal 1-norms within a factor of two (Parlett and
// Reinsch's balancing, LAPACK's dgebal without its permutations). Scaling
// by powers of two rounds nothing, so the matrix is exactly similar to A;
// the QR iterations' rounding is then epsilon times the balanced norm
// instead of A's. A linearised mechanism mixes rows of size 1 (q' = q')
// with stiffness over mass of 1.6e9 (beam_ritz(6)): unbalanced, its undamped
// poles came out with real parts of 1e-6, balanced of 1e-11.
Eigen::MatrixXd balanced(Eigen::MatrixXd A) {
  const Eigen::Index n = A.rows();
  bool converged = false;
  for (int sweep = 0; !converged && sweep < 200; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0, r = 0;
      for (Eigen::Index j = 0; j < n; ++j)
        if (j != i) {
          c += std::fabs(A(j, i));
          r += std::fabs(A(i, j));
        }
      if (c == 0 || r == 0) continue;
      const double s = c + r;
      double f = 1;
      while (c < r / 2) {
        f *= 2;
        c *= 4;
      }
      while (c >= r * 2) {
        f /= 2;
        c /= 4;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        A.row(i) /= f;
        A.col(i) *= f;
      }
    }
  }
  return A;
}

}  // namespace

std::vector<std::complex<double>> poles(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return {};
  // Eigenvalues only; the real Schur form gives exact conjugate pairs.
  Eigen::EigenSolver<Eigen::MatrixXd> eig(balanced(A), false);
  std::vector<std::complex<double>> out(eig.eigenvalues().begin(), eig.eigenvalues().end());
  sort_by_magnitude(out);
  return out;
}

}  // namespace clyde::interp
