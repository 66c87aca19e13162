// A chain as a text table, for an arm block's parameter file: reading with
// every error located (file:line:col), and writing back so that a written
// table reads as the same chain, bit for bit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "blocks/arm/chain.hpp"

namespace clyde::blocks::arm {

// The format, one item a line; a " starts a comment that runs to the end of
// the line (as in SIMNON); blank lines are ignored; columns are separated by
// spaces or tabs.
//
//   " a two-link arm
//   gravity 0 0 -9.81          " optional, base frame; this is the default
//   end_point 0.4 0 0          " optional, in the last frame; default 0 0 0
//   end_mass 0.2               " optional; default 0
//   "   a    alpha  d    theta mass  cx     cy  cz  Ixx  Iyy    Izz
//   R   0    pi/2   0.3  0     5     0     -0.15 0  0.04 0      0.04
//   R   0.5  0      0    0     1    -0.25   0   0   0    0.02   0.02  friction=0.1
//   P   0    0      0.1  0     1     0      0   0   0.01 0.01   0.01  0 0 0.001 spring=100 rest=0.2
//
// A joint line: R (revolute) or P (prismatic), then the Link fields a,
// alpha, d, theta (standard Denavit-Hartenberg, metres and radians), mass,
// the centre of mass cx cy cz in the link's frame and the inertia about it,
// Ixx Iyy Izz, on that frame's axes; optionally the off-diagonal entries
// Ixy Ixz Iyz of the inertia matrix (so I_xy = -integral of x y dm, as in
// URDF), all three or none; then optionally the joint terms as name=value:
// friction, spring, rest and damper (default 0).
//
// A number is a constant expression without spaces: decimal numbers (1,
// 0.5, 2e-3), pi, + - * / ^ (power, right-associative, binding tighter than
// unary minus: -2^2 = -4) and parentheses, e.g. pi/2, -0.5*0.3, 5*0.3^2/12.
//
// Errors read "file:line:col: error: message" with 1-based line and byte
// column (a tab counts one); a file that cannot be opened gives
// "file: error: cannot open the file (reason)". Each link is checked with
// check_link, its error pointing at the offending column.
struct DhTable {
  Chain chain;
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

// file_name is only used in the messages.
DhTable parse_dh_table(std::string_view text, std::string_view file_name);

DhTable read_dh_table(const std::string& path);

// The table for a chain: every number in its shortest exact form (angles
// that are k*pi/m, m <= 12, written so), off-diagonal inertias and joint
// terms only where nonzero.
std::string write_dh_table(const Chain& chain);

}  // namespace clyde::blocks::arm
