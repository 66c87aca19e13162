// Rigid-arm dynamics over a Chain: recursive Newton-Euler (thesis eqs.
// 2-1..2-13), the composite-rigid-body mass matrix, Featherstone's
// articulated-body forward dynamics, kinematics and energy.
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "blocks/arm/chain.hpp"

namespace clyde::blocks::arm {

using Vector6d = Eigen::Matrix<double, 6, 1>;  // spatial: (angular; linear)
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Scratch space sized for a chain, reused across calls so that the
// algorithms allocate nothing (Pinocchio's Data). The functions taking a
// chain derive what they need of it in every call, so a chain may change
// between calls as long as its number of joints does not; only
// forward_dynamics_prepared relies on what prepare_dynamics kept.
// Entry i belongs to link i + 1; vectors are in that link's frame.
struct Workspace {
  explicit Workspace(const Chain& chain);
  explicit Workspace(int joints);
  int joints() const { return n; }

  int n = 0;
  // Joint kinematics at the last q: R^(i-1)_i, p*_i = o_i - o_(i-1) and the
  // joint axis z_(i-1), the last two in frame i.
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> p_star, axis;
  // Rigid-body inertia about o_i (end mass included on the last link): mass,
  // first moment h = m c, rotational inertia J about o_i.
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> moment;
  std::vector<Eigen::Matrix3d> rot_inertia;
  // Newton-Euler.
  std::vector<Eigen::Vector3d> w, wd, vd, force, torque;
  // What prepare_dynamics derives from the chain, constant while it is:
  // each link's twist alpha as cosine and sine (exactly 1, 0 or -1 for
  // alpha = 0, +-pi/2, +-pi, so that axis-aligned twists skip their
  // multiplications), and link i's rigid-body inertia (end mass included)
  // in joint frame i: frame i-1 turned by theta_i and moved by d_i along
  // its z, where the joint's axis is z (S = e_z) and link i is fixed.
  std::vector<double> cos_twist, sin_twist;
  std::vector<Matrix6d> joint_inertia;
  // Articulated-body algorithm (Featherstone's names), in the joint frames:
  // velocity v, velocity-product acceleration c, bias force p^A,
  // acceleration a, articulated inertia I^A (set for the links between the
  // base and the tip only: the tip's is its joint_inertia, and of the first
  // only U and S' p^A are needed), U = I^A S, D = S' U, u = tau - S' p^A; the joint
  // angle's cosine and sine, the joint offset d_i.
  std::vector<Vector6d> v, c, p_a, u_vec, acc;
  std::vector<Matrix6d> i_a;
  std::vector<double> d, u, cos_joint, sin_joint, offset;
  // Mass matrix, its factorisation and an n-vector, for the CRBA solve.
  Eigen::MatrixXd m;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd tmp;
  // link_transforms: ^0T_i.
  std::vector<Eigen::Isometry3d> transforms;
};

using VectorIn = const Eigen::Ref<const Eigen::VectorXd>&;
using VectorOut = Eigen::Ref<Eigen::VectorXd>;
using MatrixOut = Eigen::Ref<Eigen::MatrixXd>;

// Every function checks the sizes of its arguments and of the workspace
// first and throws std::invalid_argument ("q has 5 entries; the chain has 6
// joints"); none checks the chain's physics (see check()).
//
// q, qd, qdd are joint positions, velocities and accelerations (rad or m);
// tau the joint torques (N m) or forces (N). Any contiguous vector binds
// without a copy (VectorXd, a segment of one, Eigen::Map over a double*);
// outputs may alias inputs.

// tau = M(q) qdd + Q(q, qd) (eq. 2-14) by recursive Newton-Euler, gravity
// as an upward acceleration of the base. tau includes the joint terms:
// (friction + damper) qd + spring (q - rest) (eqs. 2-12, 2-13).
void inverse_dynamics(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorIn qdd,
                      VectorOut tau);

// M(q), symmetric positive definite for a chain with mass beyond every joint;
// composite rigid bodies, O(n^2).
void mass_matrix(const Chain& chain, Workspace& ws, VectorIn q, MatrixOut m);

// Q(q, qd) = inverse_dynamics at qdd = 0: centrifugal, Coriolis, gravity
// and the joint terms.
void bias(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorOut q_bias);

// The gravity part of Q alone (no springs, no velocity terms).
void gravity_torque(const Chain& chain, Workspace& ws, VectorIn q, VectorOut g);

// qdd = M^-1 (tau - Q) by Featherstone's articulated-body algorithm, O(n),
// no matrix inverted: the qdd for which inverse_dynamics gives tau (so the
// joint terms act on the joints). Throws std::domain_error if a joint moves
// nothing with inertia (the acceleration is then undefined).
void forward_dynamics(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorIn tau,
                      VectorOut qdd);

// What forward_dynamics_prepared needs of the chain, into ws (see
// Workspace::cos_twist); again whenever the chain changes.
void prepare_dynamics(const Chain& chain, Workspace& ws);

// forward_dynamics for a workspace that prepare_dynamics prepared for this
// chain since it last changed: the same numbers, without deriving the
// chain's constants again (one sine and cosine a joint, no inertia set up).
void forward_dynamics_prepared(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                               VectorIn tau, VectorOut qdd);

// The same by M from mass_matrix and a Cholesky solve, O(n^3); for checking.
void forward_dynamics_crba(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                           VectorIn tau, VectorOut qdd);

// ^0T_i for i = 1..n, in ws.transforms (a reference to it is returned).
const std::vector<Eigen::Isometry3d>& link_transforms(const Chain& chain, Workspace& ws,
                                                      VectorIn q);

// The end point in base coordinates.
Eigen::Vector3d end_position(const Chain& chain, Workspace& ws, VectorIn q);

// Kinetic energy, qd' M qd / 2.
double kinetic_energy(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd);

// Gravity (zero at the base origin) plus spring potential energy.
double potential_energy(const Chain& chain, Workspace& ws, VectorIn q);

// Kinetic plus potential: constant in motion without torque, friction or
// damping.
double energy(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd);

}  // namespace clyde::blocks::arm
