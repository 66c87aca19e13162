// check(): one sentence naming the link and what is physically wrong.
#include <gtest/gtest.h>

#include <limits>

#include "blocks/arm/chain.hpp"
#include "blocks/arm/thesis.hpp"

namespace clyde::blocks::arm {
namespace {

Chain one_rod() {
  Chain c;
  Link l;
  l.a = 1;
  l.mass = 1;
  l.com = Eigen::Vector3d(-0.5, 0, 0);
  l.inertia = Eigen::Vector3d(0, 1.0 / 12, 1.0 / 12).asDiagonal();  // a thin rod: singular
  c.links = {l, l};
  return c;
}

TEST(Chain, ThinRodsAndTheThesisArmAreValid) {
  EXPECT_EQ(check(one_rod()), "");
  EXPECT_EQ(check(thesis_three_link(5, 1, 0.5, 0.3, 0.5, 0.4, 9.8, 0.0375, 0, 0.0375, 0,
                                    1.0 / 48, 1.0 / 48, 0, 1.0 / 150, 1.0 / 150)),
            "");
}

TEST(Chain, ProblemsAreSentences) {
  EXPECT_EQ(check(Chain{}), "the chain has no links.");
  Chain c = one_rod();
  c.links[1].mass = -1;
  EXPECT_EQ(check(c), "link 2: the mass is -1; it cannot be negative.");
  c = one_rod();
  c.links[0].inertia(0, 1) = 0.01;
  EXPECT_EQ(check(c), "link 1: the inertia is not symmetric.");
  c = one_rod();
  c.links[0].inertia(0, 0) = -0.01;
  EXPECT_EQ(check(c), "link 1: the inertia is not positive semi-definite (its principal "
                      "moments are -0.01, 0.0833333, 0.0833333).");
  c = one_rod();
  c.links[1].spring = -3;
  EXPECT_EQ(check(c), "link 2: the spring is -3; it cannot be negative.");
  c = one_rod();
  c.links[1].d = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check(c), "link 2: a Denavit-Hartenberg parameter is not a finite number.");
  c = one_rod();
  c.end_mass = -0.5;
  EXPECT_EQ(check(c), "the end mass is -0.5; it cannot be negative.");
}

}  // namespace
}  // namespace clyde::blocks::arm
