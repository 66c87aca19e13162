// Thesis sections 4.5 and 5: a flexible link as n equal rigid parts joined
// by n torsional springs, the first at the clamp, with the stiffness of
// eq. 4-38 (k = (n+1) EI/L) or eq. 4-38a (k = n EI/L). One chain builder
// for both blocks that use it: `springbeam` (chapter 5, clamped to the
// base) and `beam_springs` (chapter 4, clamped to a hub that turns freely).
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "blocks/arm/chain.hpp"

namespace clyde::blocks {

enum class SpringRule { Eq4_38, Eq4_38a };

// The stiffness of eq. 4-38 or 4-38a.
double spring_stiffness(int n, double E, double I, double L, SpringRule rule);

// What the chain is made of. The beam lies along base x, its joints turn
// about base z, gravity g acts along -y: parts of length L/n and mass
// rho L/n each (a thin rod: inertia m (L/n)^2 / 12 about its centre), every
// joint between them a spring of stiffness k with a damper eta k.
struct SpringChain {
  int n = 2;
  double rho = 1, L = 1, k = 1, g = 0;
  double eta = 0;  // s: Kelvin-Voigt, the material's stress E (strain + eta strain rate)
  // With a hub: a first joint without spring turning a disc of this inertia
  // about z, to which the first spring clamps the beam (the chain then has
  // n + 1 joints, the hub's first). Without: the first spring is at the base.
  std::optional<double> hub_inertia = {};
  double tip_mass = 0;  // kg, a point mass at the free end
};
arm::Chain spring_chain(const SpringChain& spec);

// The chain of `springbeam`: no hub, no tip mass, k by `rule` from E I.
arm::Chain spring_beam_chain(int n, double E, double I, double rho, double L, double g,
                             SpringRule rule, double eta = 0);

// The chain linearised about the straight pose (all q = 0, at rest):
// M q'' + C q' + K q = 0, with M the mass matrix, C the joints' friction and
// dampers, K the springs plus the gradient of the gravity torques there.
struct StraightPose {
  Eigen::MatrixXd mass, damping, stiffness;
};
StraightPose linearise(const arm::Chain& chain);

// The chain's natural frequencies (rad/s) linearised about the straight
// pose, without damping, ascending: the roots of det(K - w^2 M) = 0. A free
// hub gives a first one of (about) 0, the rigid mode.
Eigen::VectorXd eigenfrequencies(const arm::Chain& chain);
// The smallest of them.
double first_eigenfrequency(const arm::Chain& chain);

}  // namespace clyde::blocks
