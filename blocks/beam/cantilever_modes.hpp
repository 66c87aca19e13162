// The clamped-free beam's normal modes (thesis eqs. 4-22, 4-23, 4-30), the
// basis of section 4.3's time-domain model, and that model's matrices.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "blocks/beam/beam_parameters.hpp"

namespace clyde::blocks::beam {

// Mode r: x = lambda_r L, a root of cos x cosh x + 1 = 0, and
//   Phi(xi) = cosh(x xi) - cos(x xi) - sigma (sinh(x xi) - sin(x xi)),
//   sigma = (cosh x + cos x) / (sinh x + sin x), xi = position / L,
// i.e. B1 = -B3 = 1, B2 = -B4 = -sigma in eq. 4-22. With these, the
// integral of Phi^2 over the beam is exactly L, so rho Phi^2 integrates to
// the beam's mass M as eq. 4-23 asks (the thesis's ValueB1B2B3B4 computes
// B1 = 1 by a longer way).
struct CantileverMode {
  double x = 0, sigma = 0;
  // Phi at xi in [0, 1], without the cancellation of cosh - sigma sinh.
  double shape(double xi) const;
  // The integral of position * Phi over the beam, over L^2: 2 / x^2
  // (Phi'''' = lambda^4 Phi integrated by parts twice, Phi''(0) = 2 lambda^2).
  double first_moment() const { return 2 / (x * x); }
};

// The first n modes.
std::vector<CantileverMode> cantilever_modes(int n);

// Section 4.3's model with n modes, y = sum_r Phi_r(x) q_r (eq. 4-21), in
// the coordinates (theta, q_1 .. q_n): M q'' + K q = b tau. Eq. 4-27 for
// each q_r (the distributed inertial load -rho x theta'' and the tip mass's
// -m (L theta'' + y''(L))) and eq. 4-3 for theta, multiplied through by the
// beam's mass so that M is the symmetric mass matrix of the kinetic energy:
//   M_00 = I_t, M_0r = rho L^2 2/x_r^2 + m L Phi_r(1),
//   M_rs = rho L delta_rs + m Phi_r(1) Phi_s(1), K = diag(0, rho L omega_r^2).
// A force tau/a at x = a (a > 0) adds Phi_r(a/L)/a to b_r by virtual work.
// The outputs' rows: theta, y(L) = sum Phi_r(1) q_r, theta + y(L)/L.
struct ModalModel {
  Eigen::MatrixXd mass, stiffness, outputs;
  Eigen::VectorXd input;
  std::vector<CantileverMode> modes;
};
ModalModel modal_model(const BeamParameters& p, int n);

}  // namespace clyde::blocks::beam
