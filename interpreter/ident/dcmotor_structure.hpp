// The DC motor with viscous and Coulomb friction of thesis eq. 6-1,
//   a0 y'' + a1 y' + a2 y = u - f1 sigma+ - f2 sigma-,
// sigma+ = sign(w + |w|) (1 turning forwards, else 0), sigma- = sign(w - |w|)
// (-1 turning backwards, else 0), as the regression of eqs. 6-2..6-6:
// phi = u/C regressed on [s^2 y/C, s y/C, y/C, sigma+/C, sigma-/C] for
// theta = [a0 a1 a2 f1 f2].
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interpreter/ident/least_squares.hpp"
#include "interpreter/ident/state_variable_filter.hpp"

namespace clyde::interp {

// The parameters in theta's order: a0 a1 a2 f1 f2.
const std::vector<std::string>& dcmotor_parameters();

struct MotorData {
  std::vector<double> t, u, y;
  std::vector<double> speed;  // empty: the friction's direction from y's slope
};

// The output's default is the linear hold: y (an angle) is continuous, and
// a staircase's jumps reach s^2 y/C whole at the sample after them, a bias
// of order W^2 h y' (a0 seen partly as a1). The input's is the zero-order
// hold, which a sampled controller's output is exactly.
struct MotorHolds {
  Hold input = Hold::Zero;     // of u, and of sigma+ and sigma-
  Hold output = Hold::Linear;  // of y
};

// sigma+ and sigma- at the samples: from the speed's sign at t_k when a
// speed is given; otherwise from y's slope, y_k+1 - y_k for the zero-order
// hold (the mean speed over the interval the value is held for), y_k+1 -
// y_k-1 for the linear one (the ends take the one-sided difference). They
// are held as u is: eq. 6-1 holds at the samples, u_k = ... + f1 sigma+_k +
// f2 sigma-_k, and a hold is linear in the samples, so holding the
// indicators as u is held keeps the equation between the samples too.
void friction_indicators(const MotorData& d, Hold input_hold, std::vector<double>& forwards,
                         std::vector<double>& backwards);

// fixed: per parameter of dcmotor_parameters(), a value or free.
Regression dcmotor_regression(const MotorData& d, const StateVariableFilter& filter, MotorHolds holds,
                              std::vector<std::optional<double>> fixed);

}  // namespace clyde::interp
