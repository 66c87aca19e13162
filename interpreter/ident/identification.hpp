// What `ident` leaves in the session: the estimates of one model structure
// from one data set and how they were obtained, for `ident` alone to show
// again and for a later step (the open-loop simulation of the fitted model,
// an output-error fit started from them) to use.
#pragma once

#include <string>

#include "interpreter/ident/least_squares.hpp"

namespace clyde::interp {

struct Identification {
  std::string structure;       // "dcmotor"
  std::string method;          // "least squares"
  std::string input, output;   // the signals' names as given
  int data_run = 0;            // the run the data came from
  double t_first = 0, t_last = 0;
  std::string filter;          // "1/(1 + s/20)^2, zero-order hold"
  std::string speed;           // how the friction's direction was found
  LeastSquaresFit fit;
  int fit_run = 0;             // the run holding phi and phi_hat
  // An output-error fit's (method "output error"; its fit holds the
  // estimates, standard errors, rms error and condition number): where it
  // started, how it converged and how its Jacobian was had.
  Eigen::VectorXd start;
  double start_rms_error = 0;
  std::string how, jacobian;
};

}  // namespace clyde::interp
