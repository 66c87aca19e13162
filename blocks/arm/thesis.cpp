// The thesis three-link arm built from its parameters (section 3.3).
#include "blocks/arm/thesis.hpp"

#include <numbers>

namespace clyde::blocks::arm {

Chain thesis_three_link(double m1, double m2, double m3, double l1, double l2, double l3,
                        double G, double I1x, double I1y, double I1z, double I2x, double I2y,
                        double I2z, double I3x, double I3y, double I3z) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, 0, -G);
  Link waist;
  waist.alpha = std::numbers::pi / 2;
  waist.d = l1;
  waist.mass = m1;
  waist.com = Eigen::Vector3d(0, -l1 / 2, 0);  // frame 1 sits on top; its y is the vertical
  waist.inertia = Eigen::Vector3d(I1x, I1y, I1z).asDiagonal();
  Link shoulder;
  shoulder.a = l2;
  shoulder.mass = m2;
  shoulder.com = Eigen::Vector3d(-l2 / 2, 0, 0);
  shoulder.inertia = Eigen::Vector3d(I2x, I2y, I2z).asDiagonal();
  Link elbow;
  elbow.a = l3;
  elbow.mass = m3;
  elbow.com = Eigen::Vector3d(-l3 / 2, 0, 0);
  elbow.inertia = Eigen::Vector3d(I3x, I3y, I3z).asDiagonal();
  chain.links = {waist, shoulder, elbow};
  chain.end_point = Eigen::Vector3d::Zero();  // the elbow link's tip
  return chain;
}

}  // namespace clyde::blocks::arm
