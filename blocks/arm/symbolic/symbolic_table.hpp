// An arm table (the format of blocks/arm/dh_table.hpp) whose entries may be
// symbols: every column is an expression over numbers, pi and names (l2,
// m3, I3X, G), read exactly (0.3 is 3/10), so that the derivation in
// derive.hpp is exact. Two lines the numeric table does not have:
//
//   value l2 0.5      " a symbol's value, the default of the generated parameter
//
// Symbols are any name but pi, the joint variables q1.., qd1.., qdd1.. and t.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::blocks::arm::symbolic {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<Vec3, 3>;  // row-major

struct SymLink {
  bool prismatic = false;
  GiNaC::ex a = 0, alpha = 0, d = 0, theta = 0;
  GiNaC::ex mass = 0;
  Vec3 com{0, 0, 0};                      // centre of mass in frame i
  Mat3 inertia{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}};  // about the centre
  GiNaC::ex friction = 0, spring = 0, rest = 0, damper = 0;
};

struct SymChain {
  std::vector<SymLink> links;
  Vec3 gravity{0, 0, GiNaC::numeric(-981, 100)};
  GiNaC::ex end_mass = 0;
  Vec3 end_point{0, 0, 0};
  // The table's symbols in order of appearance, and the values given them.
  std::vector<GiNaC::symbol> parameters;
  std::map<std::string, GiNaC::ex> values;
  int joints() const { return static_cast<int>(links.size()); }
};

struct SymTable {
  SymChain chain;
  std::vector<std::string> errors;  // "file:line:col: error: ..."
  bool ok() const { return errors.empty(); }
};

SymTable parse_sym_table(std::string_view text, std::string_view file_name);
SymTable read_sym_table(const std::string& path);

// The joint variables of joint i (1-based), shared by every chain: the
// derivation, the simplifier and the writers refer to the same symbols.
// c(i), s(i) stand for cos q_i, sin q_i during the derivation.
struct JointSymbols {
  GiNaC::symbol q, qd, qdd, c, s;
};
const JointSymbols& joint(int i);

// One expression in the table's syntax (numbers exact, names become symbols
// in `symbols`, created there when new); throws std::invalid_argument with
// the offset and the problem ("3: expected ')'").
GiNaC::ex parse_expression(std::string_view text, std::map<std::string, GiNaC::symbol>& symbols);

// A numeric (no symbol) expression as a double; throws std::domain_error
// naming the symbols otherwise.
double to_double(const GiNaC::ex& e);

}  // namespace clyde::blocks::arm::symbolic
