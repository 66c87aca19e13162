// Energy over time for a free 6-link chain integrated with classical RK4 on
// the articulated-body forward dynamics: conserved without torque or
// friction (with and without springs), decreasing at every step with
// friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "blocks/arm/dynamics.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace clyde::blocks::arm {
namespace {

using test::random_chain;
using test::RandomChainOptions;

// y = (q, qd); ydot = (qd, ABA(q, qd, 0)).
class Rk4 {
 public:
  explicit Rk4(const Chain& chain)
      : chain_(chain), ws_(chain), n_(chain.joints()), tau_(Eigen::VectorXd::Zero(n_)),
        k1_(2 * n_), k2_(2 * n_), k3_(2 * n_), k4_(2 * n_), tmp_(2 * n_) {}

  void step(Eigen::VectorXd& y, double h) {
    rhs(y, k1_);
    tmp_ = y + 0.5 * h * k1_;
    rhs(tmp_, k2_);
    tmp_ = y + 0.5 * h * k2_;
    rhs(tmp_, k3_);
    tmp_ = y + h * k3_;
    rhs(tmp_, k4_);
    y += h / 6 * (k1_ + 2 * k2_ + 2 * k3_ + k4_);
  }

  double kinetic(const Eigen::VectorXd& y) {
    return kinetic_energy(chain_, ws_, y.head(n_), y.tail(n_));
  }
  double potential(const Eigen::VectorXd& y) { return potential_energy(chain_, ws_, y.head(n_)); }

 private:
  void rhs(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
    ydot.head(n_) = y.tail(n_);
    forward_dynamics(chain_, ws_, y.head(n_), y.tail(n_), tau_, ydot.tail(n_));
  }

  const Chain& chain_;
  Workspace ws_;
  int n_;
  Eigen::VectorXd tau_, k1_, k2_, k3_, k4_, tmp_;
};

struct EnergyRun {
  double drift;           // max |E(t) - E(0)| / max KE(t); the zero of E is arbitrary
  double max_increase;    // largest E(t+h) - E(t), relative to max KE
  double final_drop;      // (E(0) - E(T)) / E-scale
};

// The energy is sampled every `every` steps.
EnergyRun simulate(const Chain& chain, Eigen::VectorXd y, double h, double t_end, int every) {
  Rk4 rk(chain);
  double max_kinetic = rk.kinetic(y);
  const double e0 = max_kinetic + rk.potential(y);
  double e_prev = e0, max_dev = 0, max_up = -1e300;
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int k = 1; k <= steps; ++k) {
    rk.step(y, h);
    if (k % every != 0) continue;
    const double kinetic = rk.kinetic(y);
    const double e = kinetic + rk.potential(y);
    max_dev = std::max(max_dev, std::abs(e - e0));
    max_up = std::max(max_up, e - e_prev);
    max_kinetic = std::max(max_kinetic, kinetic);
    e_prev = e;
  }
  return {max_dev / max_kinetic, max_up / max_kinetic, (e0 - e_prev) / max_kinetic};
}

Eigen::VectorXd start(const Chain& chain, std::mt19937_64& rng) {
  const test::RandomState s = test::random_state(chain, rng);
  Eigen::VectorXd y(2 * chain.joints());
  y << s.q, s.qd;
  return y;
}

constexpr double kStep = 1.0 / 1280, kEnd = 10;  // 12800 steps

// A free chain without springs, revolute only (a prismatic joint would slide
// off under gravity for ever).
TEST(Energy, ConservedWithoutTorqueOrFriction) {
  std::mt19937_64 rng(61);
  RandomChainOptions o;
  o.prismatic_fraction = 0;
  const Chain chain = random_chain(6, rng, o);
  const EnergyRun r = simulate(chain, start(chain, rng), kStep, kEnd, 10);
  std::cout << "6 revolute links, 10 s RK4 h = " << kStep << ": max |E - E0| / max KE = "
            << r.drift << "\n";
  EXPECT_LE(r.drift, 1e-7);
}

TEST(Energy, ConservedWithSpringsAndMixedJoints) {
  std::mt19937_64 rng(62);
  RandomChainOptions o;
  o.springs = true;
  o.prismatic_fraction = 0.4;
  const Chain chain = random_chain(6, rng, o);
  const EnergyRun r = simulate(chain, start(chain, rng), kStep, kEnd, 10);
  std::cout << "6 mixed links with springs: max |E - E0| / max KE = " << r.drift << "\n";
  EXPECT_LE(r.drift, 1e-7);
}

TEST(Energy, DecreasesAtEveryStepWithFriction) {
  std::mt19937_64 rng(63);
  RandomChainOptions o;
  o.springs = true;
  o.friction = true;
  o.prismatic_fraction = 0.4;
  const Chain chain = random_chain(6, rng, o);
  const EnergyRun r = simulate(chain, start(chain, rng), kStep, kEnd, 1);
  std::cout << "6 mixed links with springs and friction: largest step increase / max KE = "
            << r.max_increase << ", total loss / max KE = " << r.final_drop << "\n";
  EXPECT_LE(r.max_increase, 0.0);
  EXPECT_GT(r.final_drop, 0.1);
}

}  // namespace
}  // namespace clyde::blocks::arm
