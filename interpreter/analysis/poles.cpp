#include "interpreter/analysis/poles.hpp"

#include <Eigen/Eigenvalues>

#include "interpreter/analysis/complex_list.hpp"

namespace clyde::interp {

std::vector<std::complex<double>> poles(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return {};
  // Eigenvalues only; the real Schur form gives exact conjugate pairs.
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
  std::vector<std::complex<double>> out(eig.eigenvalues().begin(), eig.eigenvalues().end());
  sort_by_magnitude(out);
  return out;
}

}  // namespace clyde::interp
