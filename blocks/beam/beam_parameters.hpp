// The physical data of thesis chapter 4's one-link flexible arm (Fig. 4.1):
// a uniform Euler-Bernoulli beam clamped to a hub of inertia I0, a point
// mass m at its tip, driven by a torque at the hub -- or, with a > 0, by a
// force normal to the beam at distance a from the hinge (Fig. 4.23).
#pragma once

#include <cmath>

namespace clyde::blocks::beam {

struct BeamParameters {
  double EI = 50;   // bending stiffness, N m^2
  double rho = 1;   // mass per unit length, kg/m
  double L = 1;     // length, m
  double I0 = 0;    // hub inertia, kg m^2
  double m = 0;     // tip mass, kg
  double a = 0;     // 0: torque at the hub; > 0: force tau/a at x = a (m)

  // I_t of eq. 4-3: the rigid body's inertia about the hub.
  double total_inertia() const { return I0 + rho * L * L * L / 3 + m * L * L; }
  // The dimensionless inertias the frequency equations need.
  double hub_ratio() const { return I0 / (rho * L * L * L); }
  double tip_ratio() const { return m / (rho * L); }
  // omega = (lambda L)^2 * frequency_scale(): lambda^4 = rho omega^2 / EI.
  double frequency_scale() const { return std::sqrt(EI / rho) / (L * L); }
};

}  // namespace clyde::blocks::beam
