#include "interpreter/analysis/zeros.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "interpreter/analysis/complex_list.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

std::optional<std::vector<std::complex<double>>> transmission_zeros(const StateSpace& sys,
                                                                    std::string& why) {
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols(), p = sys.C.rows();
  if (m != p || m == 0) {
    why = "zeros need a square channel (as many outputs as inputs), not " + count_text(p, "output") + " and " +
          count_text(m, "input");
    return std::nullopt;
  }
  const Eigen::Index k = n + m;
  Eigen::MatrixXd M(k, k), N = Eigen::MatrixXd::Zero(k, k);
  M << sys.A, sys.B, sys.C, sys.D;
  N.topLeftCorner(n, n).setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz(M, N, false);
  if (qz.info() != Eigen::Success) {
    why = "the QZ iteration on the system matrix did not converge";
    return std::nullopt;
  }
  // The QZ algorithm gives each eigenvalue as alpha / beta with |alpha| of
  // the order of |M| and |beta| at most |N| = 1 (orthogonal transformations
  // keep norms). N is singular (its m input-output rows are zero), so the
  // pencil has at least m infinite eigenvalues; rounding leaves their beta
  // at about eps instead of 0. An eigenvalue counts as finite when its
  // |beta| stands clearly above that rounding level (100 k eps) and |s| is
  // below |M| / (100 k eps): a zero larger than that cannot be told from infinity
  // in double precision anyway. Both alpha and beta at rounding level mean
  // det(M - s N) vanishes identically: a singular pencil.
  const double eps = std::numeric_limits<double>::epsilon();
  const double scale = std::max(M.norm(), 1.0);
  const double tiny_beta = 100.0 * static_cast<double>(k) * eps;
  std::vector<std::complex<double>> zeros;
  for (Eigen::Index i = 0; i < k; ++i) {
    const std::complex<double> alpha = qz.alphas()(i);
    const double beta = qz.betas()(i);
    if (std::abs(beta) <= tiny_beta && std::abs(alpha) <= tiny_beta * scale) {
      why = "every s is a zero: the system matrix [A B; C D] - s [I 0; 0 0] is singular for all s "
            "(an output independent of the inputs, or inputs acting alike)";
      return std::nullopt;
    }
    if (std::abs(beta) > tiny_beta && std::abs(beta) * scale > tiny_beta * std::abs(alpha))
      zeros.push_back(alpha / beta);
  }
  sort_by_magnitude(zeros);
  return zeros;
}

}  // namespace clyde::interp
