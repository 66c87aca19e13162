// Frequency and time responses as stored runs (Results), so that `plot`,
// `show`, `export` and `disp runs` treat them as they treat simulations.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "interpreter/analysis/linear_model.hpp"
#include "interpreter/analysis/time_response.hpp"
#include "interpreter/run/results.hpp"

namespace clyde::interp {

// The name of channel (output, input) in a column: the output's name alone
// for one input and one output, `OUTPUT_INPUT` otherwise.
std::string channel_name(const LinearModel& lm, int output, int input);

// Independent variable omega (rad/s), log_x; per channel the columns
// magnitude, dB, phase (degrees, unwrapped), real, imaginary, named
// `magnitude`, ... for one channel and `magnitude_OUTPUT_INPUT`, ... for
// several. response[k] is G(j omega[k]), outputs x inputs.
Results bode_results(const LinearModel& lm, const std::vector<double>& omega,
                     const std::vector<Eigen::MatrixXcd>& response);

// A pole-zero map: independent variable `re`, columns `pole` and `zero`
// (the imaginary part where the row is one, NaN where it is the other),
// rows by increasing real part, drawn as points.
Results pole_zero_results(const std::vector<std::complex<double>>& poles,
                          const std::vector<std::complex<double>>& zeros);

// Independent variable t; one column a channel (channel_name).
Results time_results(const LinearModel& lm, const TimeResponse& response);

}  // namespace clyde::interp
