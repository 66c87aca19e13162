// Random chains and states (random_chain.hpp).
#include "tests/blocks/support/random_chain.hpp"

#include <numbers>

namespace clyde::blocks::arm::test {

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

Chain random_chain(int joints, std::mt19937_64& rng, const RandomChainOptions& options) {
  constexpr double kPi = std::numbers::pi;
  Chain chain;
  chain.gravity = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), -9.81);
  for (int i = 0; i < joints; ++i) {
    Link l;
    l.joint = uniform(rng, 0, 1) < options.prismatic_fraction ? Link::Joint::Prismatic
                                                               : Link::Joint::Revolute;
    l.a = uniform(rng, 0, 0.5);
    l.alpha = uniform(rng, -kPi, kPi);
    l.d = uniform(rng, 0, 0.3);
    l.theta = uniform(rng, -kPi, kPi);
    l.mass = uniform(rng, 0.5, 3);
    l.com = Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2),
                            uniform(rng, -0.2, 0.2));
    // A solid box of sides x, y, z about its centre.
    const double x = uniform(rng, 0.05, 0.4), y = uniform(rng, 0.05, 0.4),
                 z = uniform(rng, 0.05, 0.4);
    const Eigen::Vector3d principal =
        l.mass / 12 * Eigen::Vector3d(y * y + z * z, x * x + z * z, x * x + y * y);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (options.products) {
      Eigen::Quaterniond qr(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                            uniform(rng, -1, 1));
      r = qr.normalized().toRotationMatrix();
    }
    l.inertia = r * principal.asDiagonal() * r.transpose();
    l.inertia = 0.5 * (l.inertia + l.inertia.transpose()).eval();
    if (options.friction) {
      l.friction = uniform(rng, 0.05, 0.5);
      l.damper = uniform(rng, 0, 0.2);
    }
    if (options.springs) {
      l.spring = uniform(rng, 5, 50);
      l.rest = uniform(rng, -0.5, 0.5);
    }
    chain.links.push_back(l);
  }
  if (options.end_mass) {
    chain.end_mass = uniform(rng, 0.1, 1);
    chain.end_point = Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2),
                                      uniform(rng, 0, 0.3));
  }
  return chain;
}

RandomState random_state(const Chain& chain, std::mt19937_64& rng) {
  const int n = chain.joints();
  RandomState s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const bool rev = chain.links[i].joint == Link::Joint::Revolute;
    s.q[i] = rev ? uniform(rng, -std::numbers::pi, std::numbers::pi) : uniform(rng, -0.5, 0.5);
    s.qd[i] = uniform(rng, -2, 2);
    s.qdd[i] = uniform(rng, -5, 5);
    s.tau[i] = uniform(rng, -10, 10);
  }
  return s;
}

}  // namespace clyde::blocks::arm::test
