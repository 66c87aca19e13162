// The exact uniform beam's natural frequencies, computed here by bisection
// on the frequency equations, independently of any block: beta L for
//   pinned-free  tan(beta L) = tanh(beta L)      3.9266, 7.0686, ...
//   clamped-free cos(beta L) cosh(beta L) = -1   1.8751, 4.6941, ...
// and omega = (beta L)^2 sqrt(EI / (rho L^4)).
#pragma once

namespace clyde::blocks::test {

double pinned_free_root(int k);   // k = 1, 2, ...
double clamped_free_root(int k);  // k = 1, 2, ...
double beam_frequency(double beta_l, double EI, double rho, double L);

}  // namespace clyde::blocks::test
