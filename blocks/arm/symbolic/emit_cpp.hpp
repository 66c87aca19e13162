// dyngen's C++ output: a function computing M(q) and Q(q, q') of a numeric
// arm (every symbol of the table given a value) from the multiple-angle
// form, compiled into a program as a native replacement of the arm block's
// CRBA and RNEA for that one arm:
//
//   namespace clyde_dyngen {
//   void NAME(const double* q, const double* qd, double* m, double* Q);
//   }
//
// m is row-major n x n. The cosines and sines of the multiple angles are
// built from cos q_i, sin q_i by the angle-sum formulas (four products each)
// rather than called, each once for all entries.
//
// After it, for a program to `syst NAME` as it does `arm`: for a table with
// names, NAME_p(p, q, qd, m, Q) over their values p; a native block
// (interpreter/system/block.hpp) with the names as parameters, states q_i,
// qd_i, inputs tau_i and q'' = M^-1 (tau - Q) by Eigen's LLT; and
// `void register_NAME_block()`, which registers it as lower-case NAME.
#pragma once

#include <ostream>
#include <string>

#include "blocks/arm/symbolic/derive.hpp"

namespace clyde::blocks::arm::symbolic {

// "" or why no source can be written (a symbol without a value; a name that
// is not a C++ identifier).
std::string write_cpp(const SymChain& chain, const Dynamics& d, Method method, const std::string& name,
                      const std::string& source, std::ostream& out);

}  // namespace clyde::blocks::arm::symbolic
