// The poles of a linear model: the eigenvalues of A (balanced first).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace clyde::interp {

// Sorted by magnitude (complex_list.hpp); a complex pair as two entries.
std::vector<std::complex<double>> poles(const Eigen::MatrixXd& A);

}  // namespace clyde::interp
