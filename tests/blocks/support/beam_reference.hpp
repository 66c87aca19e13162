// An independent evaluation of the beam's exact transfer functions for the
// tests: the thesis's own formulation (eq. 4-14's unscaled exponentials,
// the torque balance 4-9 with its integral in closed form) solved in
// 100-digit arithmetic, so that the cosh-sinh cancellation that ruins it in
// double precision costs nothing up to |s| = 1e5.
#pragma once

#include <complex>

namespace clyde::test {

struct BeamReference {
  std::complex<double> theta, deflection, tip_angle;  // per unit torque
};

BeamReference beam_reference(double EI, double rho, double L, double I0, double m,
                             std::complex<double> s);

}  // namespace clyde::test
