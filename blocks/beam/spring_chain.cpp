#include "blocks/beam/spring_chain.hpp"

#include <cmath>

#include "blocks/arm/dynamics.hpp"

namespace clyde::blocks {

double spring_stiffness(int n, double E, double I, double L, SpringRule rule) {
  const double parts = rule == SpringRule::Eq4_38 ? n + 1 : n;
  return parts * E * I / L;  // eq. 4-38 / 4-38a
}

arm::Chain spring_chain(const SpringChain& s) {
  arm::Chain c;
  if (s.hub_inertia) {
    // A disc in the x-y plane: I_zz = I0 turns with the hub; the other two
    // moments (I0/2 each, as a disc has) only make it a rigid body.
    arm::Link hub;
    hub.inertia = Eigen::Vector3d(*s.hub_inertia / 2, *s.hub_inertia / 2, *s.hub_inertia).asDiagonal();
    c.links.push_back(hub);
  }
  const double l = s.L / s.n, m = s.rho * l;
  for (int i = 0; i < s.n; ++i) {
    arm::Link link;
    link.a = l;  // planar: frame i at the far end of part i, x along it
    link.mass = m;
    link.com = {-l / 2, 0, 0};
    link.inertia = Eigen::Vector3d(0, m * l * l / 12, m * l * l / 12).asDiagonal();
    link.spring = s.k;
    link.damper = s.eta * s.k;
    c.links.push_back(link);
  }
  c.gravity = {0, -s.g, 0};
  c.end_mass = s.tip_mass;  // at the last frame's origin: the free end
  return c;
}

arm::Chain spring_beam_chain(int n, double E, double I, double rho, double L, double g,
                             SpringRule rule, double eta) {
  return spring_chain({.n = n, .rho = rho, .L = L, .k = spring_stiffness(n, E, I, L, rule),
                       .g = g, .eta = eta});
}

StraightPose linearise(const arm::Chain& chain) {
  const int n = chain.joints();
  arm::Workspace ws(chain);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  StraightPose p{Eigen::MatrixXd(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  arm::mass_matrix(chain, ws, zero, p.mass);
  // Gravity's gradient by central differences (a small correction: the
  // springs dominate).
  Eigen::VectorXd up(n), down(n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd q = zero;
    q(j) = h;
    arm::gravity_torque(chain, ws, q, up);
    q(j) = -h;
    arm::gravity_torque(chain, ws, q, down);
    p.stiffness.col(j) = (up - down) / (2 * h);
    const arm::Link& link = chain.links[static_cast<size_t>(j)];
    p.stiffness(j, j) += link.spring;
    p.damping(j, j) = link.friction + link.damper;
  }
  p.stiffness = 0.5 * (p.stiffness + p.stiffness.transpose());
  return p;
}

Eigen::VectorXd eigenfrequencies(const arm::Chain& chain) {
  const StraightPose p = linearise(chain);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(p.stiffness, p.mass);
  // A rigid mode's eigenvalue is zero up to rounding, perhaps just below.
  return modes.eigenvalues().cwiseMax(0).cwiseSqrt();
}

double first_eigenfrequency(const arm::Chain& chain) { return eigenfrequencies(chain)(0); }

}  // namespace clyde::blocks
