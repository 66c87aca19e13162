// The thesis three-link arm (section 3.3) as test oracles: recursive
// Newton-Euler inverse dynamics (eqs. 2-1..2-12), the repaired MQValue
// formulas of the appendix, a hand-coded right-hand side and the energy.
#pragma once

#include <Eigen/Dense>

namespace clyde::test {

// Waist (joint 1, vertical axis), shoulder (2) and elbow (3); theta2 and
// theta3 are measured from the horizontal; centres of mass at mid-link.
// Inertias about each link's centre of mass, on the axes of its DH frame:
// links 2 and 3: x along the link, y perpendicular to it in the vertical
// plane, z the joint axis; link 1: y is the vertical (the waist axis).
struct ThreeLinkParams {
  double l1, l2, l3;
  double m1, m2, m3;
  double G;  // gravity, along minus the vertical
  double I1x, I1y, I1z;
  double I2x, I2y, I2z;
  double I3x, I3y, I3z;
};

// The defaults printed in the appendix listing MQValue (m = 25, 5, 10;
// G = 9.801; inertias rounded to three digits as printed).
ThreeLinkParams thesis_listing();

// Section 3.3.3 (the figures): uniform thin rods, m = (5, 1, 0.5),
// l = (0.3, 0.5, 0.4), G = 9.8, inertia about a rod's own axis 0 and m l^2/12
// about the two others (the model of shared/reference/README.md).
ThreeLinkParams thesis_figures();

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// eqs. 2-1..2-12: joint torques for the motion (q, qd, qdd), gravity included
// (eq. 2-14: tau = M(q) qdd + Q(q, qd)).
Vec3 newton_euler_torque(const ThreeLinkParams& p, const Vec3& q,
                         const Vec3& qd, const Vec3& qdd);

// Column j: the torque for qdd = e_j at zero velocity and zero gravity.
Mat3 newton_euler_M(const ThreeLinkParams& p, const Vec3& q);

// The torque at zero acceleration (centrifugal, Coriolis and gravity).
Vec3 newton_euler_Q(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd);

// The gravity stiffness dQ/dq at rest (qd = 0), by the five-point stencil
// with step h: the reference the Jacobians of the arm are checked against.
Mat3 gravity_stiffness(const ThreeLinkParams& p, const Vec3& q, double h = 1e-3);

// The appendix MQValue system, repaired, transcribed statement by statement
// from scripts/thesis/MQValue.t: M, its inverse by the listing's cofactors,
// and Q.
struct ListingMQ {
  Mat3 M;
  Mat3 Minv;
  Vec3 Q;
};
ListingMQ listing_MQ(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd);

// ThreeLinkSys + MQValue as one function: y = (theta1..3, thetadot1..3),
// ydot = (thetadot, M^-1 (torque - Q)) (eq. 3-1). Hand-coded, each sine and
// cosine computed once; the baseline for benchmarks.
void hand_coded_rhs(const ThreeLinkParams& p, const double torque[3],
                    const double y[6], double ydot[6]);

// Kinetic plus potential energy (potential zero at the base).
double energy(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd);

}  // namespace clyde::test
