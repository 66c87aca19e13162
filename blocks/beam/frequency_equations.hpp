// The beam's frequency equations as real functions of x = lambda L
// (lambda^4 = rho omega^2 / EI), each divided by cosh x so that it stays
// bounded and its roots keep full precision for any x, and the root finder
// that brackets them on a grid and refines each with TOMS 748.
#pragma once

#include <functional>
#include <vector>

namespace clyde::blocks::beam {

// Clamped-free (cantilever, eq. 4-30): cos x cosh x + 1 = 0.
double clamped_free(double x);
// Pinned-free: tan x = tanh x, as sin x cosh x - cos x sinh x = 0.
double pinned_free(double x);
// The hub (dimensionless inertia Ih = I0/(rho L^3)) clamping the beam, tip
// mass (Mt = m/(rho L)), no damping: with p = Ih x^3 and q = Mt x,
//   (1 - p q)(sin x cosh x - cos x sinh x) + 2 q sin x sinh x + p (1 + cos x cosh x) = 0,
// divided by cosh x (1 + p)(1 + q). It is pinned_free at Ih = Mt = 0 and
// tends to clamped_free as Ih grows. Near x = 0 it behaves as
// 2 (Ih + 1/3 + Mt) x^3 / (1 + p)(1 + q): the rigid body, no root for x > 0.
double hub_beam_tip(double x, double Ih, double Mt);

// The first `count` roots x > 0 of f, in increasing order: sign changes on
// a grid that doubles from 1e-3 step up to step/8 (for the small first root
// of a heavy tip mass or hub) and then has spacing `step`, each refined by
// Boost's toms748_solve to full double precision. Stops at x = limit with
// fewer roots if there are no more. The functions above have roots spaced
// about pi apart, so a step of pi/16 cannot step over two.
std::vector<double> real_roots(const std::function<double(double)>& f, int count, double step,
                               double limit);

}  // namespace clyde::blocks::beam
