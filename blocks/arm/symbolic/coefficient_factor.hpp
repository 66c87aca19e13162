// The factored form of a coefficient of the multiple-angle form
// (trig_form.hpp), found in time linear in its number of terms: GiNaC's
// factor() is a full multivariate factorisation, which took most of the
// generation time (a 42-term coefficient of a four-link arm: 150 ms) and
// grows far faster than the coefficients do.
//
// What the coefficients of an arm's M and Q factor into is known: a
// monomial content (l2*l3*m3), an integer content, and for the velocity
// terms of Q a product of a polynomial in the parameters and a quadratic
// form in the joint rates, (l3^2*m3+4*I3Y-4*I3X)*(qd2+qd3)*qd1. So: pull
// out the contents, then split by the joint-rate monomials; when every
// rate monomial's parameter polynomial is a rational multiple of one
// polynomial P, the coefficient is P times a polynomial in the rates; each
// factor is treated the same way again.
#pragma once

#include <ginac/ginac.h>

namespace clyde::blocks::arm::symbolic {

// An expression equal to e (expanded polynomial, or anything else returned
// as it is) as a product: number, monomial, and primitive sums (integer
// content 1), none of them expanded into the others. `joints` says which
// qd_i, qdd_i are the joint rates.
GiNaC::ex factor_coefficient(const GiNaC::ex& e, int joints);

}  // namespace clyde::blocks::arm::symbolic
