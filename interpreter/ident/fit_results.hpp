// An equation-error fit as a stored run (Results), so that `plot`, `show`,
// `export` and `disp runs` see it: the filtered input phi, its prediction
// phi_hat = X theta and their difference, against the data's time; and,
// when the fitted model was simulated open loop, the data's u and y beside
// the model's y.
#pragma once

#include <vector>

#include "interpreter/ident/dcmotor_simulation.hpp"
#include "interpreter/ident/least_squares.hpp"
#include "interpreter/run/results.hpp"

namespace clyde::interp {

// Columns phi, phi_hat, residual (phi - phi_hat); time as t. With the
// open-loop comparison of `data` also u, y, y_model and y_error (y -
// y_model).
Results fit_results(const std::vector<double>& t, const LeastSquaresFit& fit, const Eigen::VectorXd& phi,
                    const MotorData* data = nullptr, const OpenLoopComparison* open_loop = nullptr);

}  // namespace clyde::interp
