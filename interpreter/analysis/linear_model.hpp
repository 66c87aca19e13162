// A model's behaviour near one point as x' = A x + B u, y = C x + D u, with
// the names of its states, inputs and outputs and how it was obtained: what
// `linearize` makes and `disp linear`, `poles`, `zeros`, `bode`, `step` and
// `impulse` work on.
#pragma once

#include <string>
#include <vector>

#include "interpreter/system/analytic_response.hpp"

namespace clyde::interp {

struct LinearModel {
  StateSpace ss;  // A n x n, B n x m, C p x n, D p x m
  std::vector<std::string> states, inputs, outputs;
  // How the matrices were obtained: "automatic differentiation of the
  // tapes", "central differences of ...", "modal expansion, 20 modes".
  std::string method;

  int order() const { return static_cast<int>(ss.A.rows()); }
  int input_count() const { return static_cast<int>(ss.B.cols()); }
  int output_count() const { return static_cast<int>(ss.C.rows()); }
};

}  // namespace clyde::interp
