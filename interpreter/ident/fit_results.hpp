// An equation-error fit as a stored run (Results), so that `plot`, `show`,
// `export` and `disp runs` see it: the filtered input phi, its prediction
// phi_hat = X theta and their difference, against the data's time.
#pragma once

#include <vector>

#include "interpreter/ident/least_squares.hpp"
#include "interpreter/run/results.hpp"

namespace clyde::interp {

// Columns phi, phi_hat, residual (phi - phi_hat); time as t.
Results fit_results(const std::vector<double>& t, const LeastSquaresFit& fit, const Eigen::VectorXd& phi);

}  // namespace clyde::interp
