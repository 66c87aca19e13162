// The multiple-angle coefficients of an expanded polynomial in c_i = cos q_i
// and s_i = sin q_i, by a rewrite of each monomial on its own (linear in the
// number of monomials): c_i^a s_i^b is a short Fourier series in q_i with
// rational coefficients (tabulated once per a, b), a monomial over several
// joints the product of its joints' series. It replaces substituting
// c_i = (z_i + 1/z_i)/2, s_i = (z_i - 1/z_i)/(2i) and expanding the whole
// entry in GiNaC (laurent() in trig_form.hpp), which took three quarters of
// the multiple-angle form's time for six links; only the half of the
// series with k's first nonzero entry positive is formed, the other half
// being its conjugate. The terms are collected as sparse_poly.hpp rows
// (grouped by k, combined by sorting), not as GiNaC products and sums.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <vector>

namespace clyde::blocks::arm::symbolic {

struct AngleCoefficients {
  GiNaC::ex cos = 0, sin = 0;  // expanded; sin is 0 for k = 0
};

// e = sum over k of cos(k.q) A_k + sin(k.q) B_k, k's first nonzero entry
// positive, or k = 0 for the constant term; terms whose A_k and B_k are both
// 0 are left out. Nothing when e holds cos or sin of an expression (only
// laurent() reads those).
std::optional<std::map<std::vector<int>, AngleCoefficients>> multiple_angles(const GiNaC::ex& expanded,
                                                                            int joints);

}  // namespace clyde::blocks::arm::symbolic
