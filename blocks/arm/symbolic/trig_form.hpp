// The compact form of an expression in c_i = cos q_i, s_i = sin q_i: a sum
// of cosines and sines of integer combinations of the joint angles (the
// multiple-angle form the thesis prints, cos 2(q2+q3) rather than products
// of four sines and cosines), each with its coefficient factored, over one
// common integer denominator.
//
// How: c_i = (z_i + 1/z_i)/2 and s_i = (z_i - 1/z_i)/(2i), expanded, is a
// Laurent polynomial in the z_i; the terms z^k and z^-k pair into
// A cos(k.q) + B sin(k.q), k's first nonzero entry positive. The form is
// unique (a Fourier series), so equal expressions give equal forms.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace clyde::blocks::arm::symbolic {

struct TrigTerm {
  std::vector<int> k;  // multiples of q_1..q_n; all zero for the constant term
  bool sine = false;
  GiNaC::ex coeff;     // free of c_i, s_i; factored where that is shorter
};

struct CompactForm {
  GiNaC::numeric den = 1;  // the entry is (sum of terms) / den
  std::vector<TrigTerm> terms;
};

CompactForm compact(const GiNaC::ex& e, int joints);

// The Laurent polynomial in z_i of an expression in c_i, s_i and in
// cos, sin of integer combinations of the q_i: a canonical form, so two such
// expressions are equal exactly when the difference of these expands to 0.
GiNaC::ex laurent(const GiNaC::ex& e, int joints);

// The form back as an expression in cos(k.q), sin(k.q) of the symbols q_i.
GiNaC::ex to_ex(const CompactForm& f);

// Clyde: q1, qd1 as in the text output; System: theta1, thetadot1 as the
// thesis's MQValue names them (Clyde's names ignore case, so q1 would be Q1);
// Latex: q_i as \theta_i (joint angles); LatexQ: q_i as q_i, for the Ritz
// link, whose coordinates past the first are deflections, not angles.
enum class Style { Clyde, System, Latex, LatexQ };
inline bool is_latex(Style s) { return s == Style::Latex || s == Style::LatexQ; }

// "(4*m3*l2*l3*cos(q3)+...)/8" (Clyde's expression syntax, pi written
// pi), or the LaTeX of it (q_i as \theta_i, q'_i as \dot\theta_i; LatexQ:
// q_{i}, \dot{q}_{i}).
std::string format(const CompactForm& f, Style style);

// Operation count of an expression as written by format (each + - * / ^
// and function call counts one): the size measure of the bench.
int operation_count(const std::string& clyde_text);

}  // namespace clyde::blocks::arm::symbolic
