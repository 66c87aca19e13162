// The description of a rigid serial arm: links in standard Denavit-Hartenberg
// form with their mass properties and joint terms, and its validation. Only
// data; the algorithms over it are in dynamics.hpp.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace clyde::blocks::arm {

// One link and the joint that drives it (joint i moves link i).
//
// Standard Denavit-Hartenberg, as in Fu, Gonzalez & Lee and the thesis
// (section 2.3.2.1): the transform from frame i-1 to frame i is
//   A_i = Rot_z(theta_i [+ q_i if revolute]) Trans_z(d_i [+ q_i if prismatic])
//         Trans_x(a_i) Rot_x(alpha_i),
// the joint axis is z_(i-1), and frame i sits at the far end of link i.
struct Link {
  enum class Joint { Revolute, Prismatic };
  Joint joint = Joint::Revolute;
  double a = 0, alpha = 0, d = 0, theta = 0;

  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // centre of mass, in frame i
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre, frame i's axes

  // Joint terms added to the joint's torque (force, if prismatic):
  //   friction * qd + spring * (q - rest) + damper * qd.
  // friction is the viscous b_i of eq. 2-12; damper is the spring's damper
  // (viscous too; kept apart so a spring-damper can be set as one pair).
  double friction = 0;
  double spring = 0, rest = 0;
  double damper = 0;
};

// A serial chain from the base (frame 0) outwards.
struct Chain {
  std::vector<Link> links;
  Eigen::Vector3d gravity{0, 0, -9.81};  // acceleration of gravity, base frame
  double end_mass = 0;                   // a point mass (payload) at end_point
  Eigen::Vector3d end_point = Eigen::Vector3d::Zero();  // tool point, last frame

  int joints() const { return static_cast<int>(links.size()); }
};

// Which field of a link a problem is about (lets a table reader point at the
// column).
enum class LinkField { Geometry, Mass, Com, Inertia, Friction, Spring, Rest, Damper };

struct LinkProblem {
  LinkField field;
  std::string message;  // a sentence without the link's number
};

// The first thing physically wrong with a link, if any: a non-finite number,
// a negative mass, friction, spring or damper, or an inertia that is not
// symmetric positive semi-definite or whose principal moments break the
// triangle inequality (no rigid body has them). Singular inertias are allowed:
// the thesis's links are thin rods.
std::optional<LinkProblem> check_link(const Link& link);

// "" if the chain can be simulated, else one sentence saying what is wrong
// ("link 3: the mass is -1; a mass cannot be negative."). The algorithms do not
// call it: check once when a chain is built or loaded.
std::string check(const Chain& chain);

}  // namespace clyde::blocks::arm
