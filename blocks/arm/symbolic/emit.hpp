// What dyngen writes from derived dynamics: the entries as plain text or
// LaTeX, and a CONTINUOUS SYSTEM in the shape of the thesis's MQValue
// (inputs theta1..thetan, thetadot1..thetadotn; outputs M11..Mnn, Q1..Qn) that `syst` loads.
#pragma once

#include <ostream>
#include <string>

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/trig_form.hpp"

namespace clyde::blocks::arm::symbolic {

// "M(1,1) = ..." a line, then "Q(1) = ..." (Lagrange-Euler: also H(i,j) and
// C(i)); every entry in the compact form of trig_form.hpp.
void write_entries(const Dynamics& d, Method method, Style style, std::ostream& out);

// The system `name`, its parameters the table's symbols with the values its
// value lines give; "" or the message naming the symbols without a value.
std::string write_system(const SymChain& chain, const Dynamics& d, Method method,
                         const std::string& name, const std::string& source, std::ostream& out);

// How the motion system solves M q'' = tau - Q for q''.
enum class Solve {
  // Numerically at every evaluation: a Cholesky factorisation written out
  // as assignments (L_ij, then the two triangular solves); no symbolic
  // inverse is formed, and it serves any number of joints.
  Cholesky,
  // Symbolically, once, here: M^-1 = adj(M) / det(M) in the entries of M
  // (Cramer's rule by GiNaC, as the thesis's MQValue gives MMij), then
  // q'' = M^-1 (tau - Q). The cofactors grow as (n-1)!, so up to 4 joints.
  Inverse,
};
inline constexpr int kMaxInverseJoints = 4;

// The system that integrates q'' itself: STATE theta_i thetadot_i, INPUT
// tau_i (default 0), M and Q as above, and q'' = M^-1 (tau - Q) solved as
// `solve` says.
std::string write_motion_system(const SymChain& chain, const Dynamics& d, Method method,
                                const std::string& name, const std::string& source,
                                std::ostream& out, Solve solve = Solve::Cholesky);

}  // namespace clyde::blocks::arm::symbolic
