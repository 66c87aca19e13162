// The transmission zeros of a square linear system: the values s where the
// Rosenbrock system matrix [sI - A, -B; C, D] loses rank.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/system/analytic_response.hpp"

namespace clyde::interp {

// The finite generalised eigenvalues of the pencil [A B; C D] - s [I 0; 0 0],
// sorted by magnitude (complex_list.hpp). The system must be square (as many
// outputs as inputs, at least one); nothing with `why` when it is not, or
// when the pencil is singular (its determinant vanishes for every s, as when
// an output does not depend on the inputs at all, so every s is a zero).
std::optional<std::vector<std::complex<double>>> transmission_zeros(const StateSpace& sys,
                                                                    std::string& why);

}  // namespace clyde::interp
