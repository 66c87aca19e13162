// Random but physical chains and states for the arm tests and benchmark:
// mixed revolute/prismatic joints, box-shaped links (so inertias satisfy the
// triangle inequality), an end mass, optional joint terms.
#pragma once

#include <Eigen/Dense>

#include <random>

#include "blocks/arm/chain.hpp"

namespace clyde::blocks::arm::test {

struct RandomChainOptions {
  double prismatic_fraction = 0.3;
  bool friction = false;  // friction and damper
  bool springs = false;
  bool end_mass = true;
  bool products = true;   // rotate the links' principal axes
};

Chain random_chain(int joints, std::mt19937_64& rng, const RandomChainOptions& options = {});

struct RandomState {
  Eigen::VectorXd q, qd, qdd, tau;
};

// Angles in [-pi, pi], slides in [-0.5, 0.5], rates in [-2, 2],
// accelerations in [-5, 5], torques in [-10, 10].
RandomState random_state(const Chain& chain, std::mt19937_64& rng);

}  // namespace clyde::blocks::arm::test
