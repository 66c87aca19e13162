// Thesis eqs. 4-8..4-17: the beam's exact response to the hub torque at
// any complex s, by solving the boundary-value problem rather than through
// appendix 3's closed forms (whose e^(8 beta L) overflow near |s| = 1e5).
//
// In xi = x/L and W = w/L, w = y + x theta the absolute deflection, the
// transformed beam equation 4-8 is W'''' = z W with z = -rho s^2 L^4/EI;
// the conditions are W(0) = 0, W'(0) = Theta (4-10, 4-11), W''(1) = 0
// (4-12), W'''(1) + Mt z W(1) = 0 (4-13) and the hub's balance
// I0 s^2 Theta = Gamma + EI w''(0), which is eq. 4-9 with its integral
// integrated by parts through 4-8. Two representations keep every digit:
//  - |z| <= 16: Krylov's functions S_k(xi) = sum z^n xi^(4n+k)/(4n+k)!,
//    entire power series in z, with Theta scaled by z so that the rigid
//    body's 1/s^2 is exact and y(L) is formed without cancellation;
//  - otherwise: the four exponentials e^(r (xi - xi_r)), r^4 = z, each
//    scaled to 1 at the end where it is largest (xi_r = 1 when Re r > 0),
//    so that no entry of the 5x5 system exceeds 1 and the cosh-sinh
//    cancellation of the closed forms never happens.
// The forced beam (a > 0) adds the point force F = Gamma/a at xi = a/L as
// a particular solution (the Krylov S_3 past the force, or the free beam's
// Green's function decaying away from it) and takes the torque off the hub.
#pragma once

#include <complex>

#include "blocks/beam/beam_parameters.hpp"

namespace clyde::blocks::beam {

using Complex = std::complex<double>;

// Per unit input: hub angle Theta/Gamma (G1 of eq. 4-17), tip deflection
// Y(L)/Gamma, tip angle (Y(L)/L + Theta)/Gamma (G of eq. 4-16).
struct Channels {
  Complex theta, deflection, tip_angle;
};

Channels exact_response(const BeamParameters& p, Complex s);

}  // namespace clyde::blocks::beam
