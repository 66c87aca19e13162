// The dynamics algorithms over (chain, workspace, q, qd, ...). Newton-Euler
// follows the thesis's eqs. 2-1..2-13 vector by vector; the mass matrix and
// forward dynamics use spatial (6-d) vectors in each link's own frame.
#include "blocks/arm/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clyde::blocks::arm {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// --- argument checks ---------------------------------------------------------

std::string joints_text(Eigen::Index n) {
  return std::to_string(n) + (n == 1 ? " joint" : " joints");
}

void check_workspace(const Chain& chain, const Workspace& ws) {
  if (ws.n != chain.joints())
    throw std::invalid_argument("the workspace is for " + joints_text(ws.n) + "; the chain has " +
                                joints_text(chain.joints()) + " (make it with Workspace(chain))");
}

void check_size(const char* name, Eigen::Index size, int n) {
  if (size != n)
    throw std::invalid_argument(std::string(name) + " has " + std::to_string(size) +
                                (size == 1 ? " entry" : " entries") + "; the chain has " +
                                joints_text(n));
}

void check_matrix(const char* name, Eigen::Index rows, Eigen::Index cols, int n) {
  if (rows != n || cols != n)
    throw std::invalid_argument(std::string(name) + " is " + std::to_string(rows) + "x" +
                                std::to_string(cols) + "; the chain has " + joints_text(n) +
                                " (expected " + std::to_string(n) + "x" + std::to_string(n) + ")");
}

// --- kinematics and inertia ----------------------------------------------------

bool revolute(const Link& l) { return l.joint == Link::Joint::Revolute; }

Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// Per link: R^(i-1)_i = Rot_z(theta) Rot_x(alpha); p*_i, the origin o_i from
// o_(i-1), and the joint axis z_(i-1), both in frame i (section 2.3.2.1).
void joint_kinematics(const Chain& chain, Workspace& ws, const double* q) {
  for (int i = 0; i < ws.n; ++i) {
    const Link& l = chain.links[i];
    const double theta = revolute(l) ? l.theta + q[i] : l.theta;
    const double d = revolute(l) ? l.d : l.d + q[i];
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(l.alpha), sa = std::sin(l.alpha);
    ws.rot[i] << ct, -st * ca, st * sa,
                 st, ct * ca, -ct * sa,
                 0, sa, ca;
    ws.axis[i] = Vec3(0, sa, ca);
    ws.p_star[i] = Vec3(l.a, d * sa, d * ca);
  }
}

// m (|p|^2 1 - p p'): a point mass's rotational inertia about the origin.
Mat3 point_inertia(double m, const Vec3& p) {
  return m * (p.squaredNorm() * Mat3::Identity() - p * p.transpose());
}

// Each link's rigid-body inertia about o_i; the end mass rides on the last.
void body_inertias(const Chain& chain, Workspace& ws) {
  for (int i = 0; i < ws.n; ++i) {
    const Link& l = chain.links[i];
    ws.mass[i] = l.mass;
    ws.moment[i] = l.mass * l.com;
    ws.rot_inertia[i] = l.inertia + point_inertia(l.mass, l.com);  // parallel axes
  }
  if (ws.n > 0 && chain.end_mass != 0) {
    const int last = ws.n - 1;
    ws.mass[last] += chain.end_mass;
    ws.moment[last] += chain.end_mass * chain.end_point;
    ws.rot_inertia[last] += point_inertia(chain.end_mass, chain.end_point);
  }
}

// The joint's motion subspace at o_i in frame i: a rotation about z_(i-1)
// through o_(i-1) = -p*, or a slide along it.
Vector6d motion_subspace(const Link& l, const Vec3& axis, const Vec3& p_star) {
  Vector6d s;
  if (revolute(l))
    s << axis, axis.cross(p_star);
  else
    s << Vec3::Zero(), axis;
  return s;
}

double joint_terms(const Link& l, double q, double qd) {
  return (l.friction + l.damper) * qd + l.spring * (q - l.rest);
}

// --- spatial algebra, (angular; linear), each vector in its link's frame -----

// Frame i-1 -> frame i: w' = R' w, v' = R' v + w' x p*.
Vector6d motion_to_child(const Mat3& r, const Vec3& p_star, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = r.transpose() * m.head<3>();
  out.tail<3>() = r.transpose() * m.tail<3>() + out.head<3>().cross(p_star);
  return out;
}

// Frame i -> frame i-1 (the dual): n' = R (n + p* x f), f' = R f.
Vector6d force_to_parent(const Mat3& r, const Vec3& p_star, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = r * (f.head<3>() + p_star.cross(f.tail<3>()));
  out.tail<3>() = r * f.tail<3>();
  return out;
}

// X' I X for X from frame i-1 to frame i: shift the origin from o_i to
// o_(i-1) (still on frame i's axes), then rotate the blocks into frame i-1.
Matrix6d inertia_to_parent(const Mat3& r, const Vec3& p_star, const Matrix6d& in) {
  const Mat3 a = in.topLeftCorner<3, 3>(), b = in.topRightCorner<3, 3>();
  const Mat3 c = in.bottomRightCorner<3, 3>();
  const Mat3 px = skew(p_star);
  const Mat3 pxc = px * c;
  const Mat3 b_shift = b + pxc;
  const Mat3 a_shift = a + px * b.transpose() - b * px - pxc * px;
  Matrix6d out;
  out.topLeftCorner<3, 3>() = r * a_shift * r.transpose();
  out.topRightCorner<3, 3>() = r * b_shift * r.transpose();
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>() = r * c * r.transpose();
  return out;
}

// Motion cross product v x m.
Vector6d cross_motion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

// Force cross product v x* f.
Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// [J, h x; (h x)', m 1]: the rigid body's spatial inertia about o_i.
Matrix6d spatial_inertia(double m, const Vec3& h, const Mat3& j) {
  Matrix6d out;
  const Mat3 hx = skew(h);
  out.topLeftCorner<3, 3>() = j;
  out.topRightCorner<3, 3>() = hx;
  out.bottomLeftCorner<3, 3>() = hx.transpose();
  out.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return out;
}

// --- recursive Newton-Euler ------------------------------------------------------

// qd, qdd null mean zero; tau gets the joint terms if joint_terms is set.
void newton_euler(const Chain& chain, Workspace& ws, const double* q, const double* qd,
                  const double* qdd, bool with_gravity, bool with_joint_terms, double* tau) {
  joint_kinematics(chain, ws, q);
  const int n = ws.n;
  // Gravity as an upward acceleration of the base: vdot_0 = -g.
  Vec3 w_prev = Vec3::Zero(), wd_prev = Vec3::Zero();
  Vec3 vd_prev = with_gravity ? Vec3(-chain.gravity) : Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Link& l = chain.links[i];
    const Mat3& r = ws.rot[i];
    const Vec3& z = ws.axis[i];  // R^i_(i-1) Z_0
    const Vec3& p = ws.p_star[i];
    const double qdi = qd ? qd[i] : 0, qddi = qdd ? qdd[i] : 0;
    const Vec3 w_in = r.transpose() * w_prev;
    const Vec3 wd_in = r.transpose() * wd_prev;
    const Vec3 vd_in = r.transpose() * vd_prev;
    Vec3& w = ws.w[i];
    Vec3& wd = ws.wd[i];
    Vec3& vd = ws.vd[i];
    if (revolute(l)) {
      w = w_in + z * qdi;                                // eq. 2-1
      wd = wd_in + z * qddi + w_in.cross(z * qdi);       // eq. 2-2
      vd = wd.cross(p) + w.cross(w.cross(p)) + vd_in;    // eq. 2-3
    } else {
      w = w_in;                                          // eq. 2-5
      wd = wd_in;                                        // eq. 2-6
      // eq. 2-7 (its "wdot p*" is the cross product wdot x p*).
      vd = vd_in + z * qddi + wd.cross(p) + 2 * w.cross(z * qdi) + w.cross(w.cross(p));
    }
    const Vec3& s = l.com;
    const Vec3 a = wd.cross(s) + w.cross(w.cross(s)) + vd;  // eqs. 2-4, 2-8
    ws.force[i] = l.mass * a;                               // eq. 2-9
    // The link's own terms of eq. 2-11, about o_(i-1); the Euler term is
    // I wdot + w x I w (printed I w).
    ws.torque[i] = (p + s).cross(ws.force[i]) + l.inertia * wd + w.cross(l.inertia * w);
    if (i == n - 1 && chain.end_mass != 0) {
      const Vec3& e = chain.end_point;
      const Vec3 f_end = chain.end_mass * (wd.cross(e) + w.cross(w.cross(e)) + vd);
      ws.force[i] += f_end;
      ws.torque[i] += (p + e).cross(f_end);
    }
    w_prev = w;
    wd_prev = wd;
    vd_prev = vd;
  }

  // Backward: f, n of link i+1 on link i, already in frame i.
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = chain.links[i];
    const Vec3 f = f_next + ws.force[i];                                 // eq. 2-10
    const Vec3 m = n_next + ws.p_star[i].cross(f_next) + ws.torque[i];   // eq. 2-11
    double t = revolute(l) ? m.dot(ws.axis[i]) : f.dot(ws.axis[i]);     // eqs. 2-12, 2-13
    if (with_joint_terms) t += joint_terms(l, q[i], qd ? qd[i] : 0);
    tau[i] = t;
    f_next = ws.rot[i] * f;
    n_next = ws.rot[i] * m;
  }
}

}  // namespace

// --- workspace -----------------------------------------------------------------

Workspace::Workspace(const Chain& chain) : Workspace(chain.joints()) {}

Workspace::Workspace(int joints) : n(joints), llt(std::max(joints, 0)) {
  if (joints < 0) throw std::invalid_argument("a workspace needs a joint count >= 0");
  const auto size = static_cast<std::size_t>(joints);
  rot.resize(size);
  p_star.resize(size);
  axis.resize(size);
  mass.resize(size);
  moment.resize(size);
  rot_inertia.resize(size);
  w.resize(size);
  wd.resize(size);
  vd.resize(size);
  force.resize(size);
  torque.resize(size);
  s.resize(size);
  v.resize(size);
  c.resize(size);
  p_a.resize(size);
  u_vec.resize(size);
  acc.resize(size);
  i_a.resize(size);
  d.resize(size);
  u.resize(size);
  // LLT(size) leaves its status unset, and copying a Workspace would read
  // it; one factorisation sets it (and sizes the storage).
  m.setIdentity(joints, joints);
  llt.compute(m);
  m.setZero();
  tmp.setZero(joints);
  transforms.resize(size);
}

// --- public algorithms -------------------------------------------------------------

void inverse_dynamics(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorIn qdd,
                      VectorOut tau) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  check_size("qdd", qdd.size(), n);
  check_size("tau", tau.size(), n);
  newton_euler(chain, ws, q.data(), qd.data(), qdd.data(), true, true, tau.data());
}

void bias(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorOut q_bias) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  check_size("Q", q_bias.size(), n);
  newton_euler(chain, ws, q.data(), qd.data(), nullptr, true, true, q_bias.data());
}

void gravity_torque(const Chain& chain, Workspace& ws, VectorIn q, VectorOut g) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("g", g.size(), n);
  newton_euler(chain, ws, q.data(), nullptr, nullptr, true, false, g.data());
}

void mass_matrix(const Chain& chain, Workspace& ws, VectorIn q, MatrixOut m) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_matrix("M", m.rows(), m.cols(), n);
  joint_kinematics(chain, ws, q.data());
  body_inertias(chain, ws);

  // Composite rigid bodies: link i and everything beyond it, about o_i in
  // frame i, accumulated from the tip (ws.mass etc. become the composites).
  for (int i = n - 1; i > 0; --i) {
    const double mi = ws.mass[i];
    const Vec3& h = ws.moment[i];
    const Vec3& r = ws.p_star[i];  // o_i seen from o_(i-1)
    const Mat3& rot = ws.rot[i];
    const Vec3 h_shift = h + mi * r;
    const Mat3 j_shift = ws.rot_inertia[i] + point_inertia(mi, r) +
                         2 * r.dot(h) * Mat3::Identity() - r * h.transpose() - h * r.transpose();
    ws.mass[i - 1] += mi;
    ws.moment[i - 1] += rot * h_shift;
    ws.rot_inertia[i - 1] += rot * j_shift * rot.transpose();
  }

  // M_ij = S_j' X' (I^c_i S_i) for j <= i: the force that accelerating joint i
  // alone needs, carried down the chain.
  for (int i = 0; i < n; ++i) {
    const Vector6d si = motion_subspace(chain.links[i], ws.axis[i], ws.p_star[i]);
    const Vec3 sw = si.head<3>(), sv = si.tail<3>();
    Vector6d f;
    f.head<3>() = ws.rot_inertia[i] * sw + ws.moment[i].cross(sv);
    f.tail<3>() = ws.mass[i] * sv + sw.cross(ws.moment[i]);
    m(i, i) = si.dot(f);
    for (int j = i; j > 0; --j) {
      f = force_to_parent(ws.rot[j], ws.p_star[j], f);
      const double mji =
          motion_subspace(chain.links[j - 1], ws.axis[j - 1], ws.p_star[j - 1]).dot(f);
      m(j - 1, i) = mji;
      m(i, j - 1) = mji;
    }
  }
}

void forward_dynamics(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorIn tau,
                      VectorOut qdd) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  check_size("tau", tau.size(), n);
  check_size("qdd", qdd.size(), n);
  joint_kinematics(chain, ws, q.data());
  body_inertias(chain, ws);

  // Pass 1, outwards: velocities, velocity-product accelerations c_i, and
  // each body's own inertia and bias force.
  for (int i = 0; i < n; ++i) {
    ws.s[i] = motion_subspace(chain.links[i], ws.axis[i], ws.p_star[i]);
    const Vector6d v_joint = ws.s[i] * qd[i];
    ws.v[i] = i == 0 ? v_joint : Vector6d(motion_to_child(ws.rot[i], ws.p_star[i], ws.v[i - 1]) + v_joint);
    ws.c[i] = cross_motion(ws.v[i], v_joint);
    ws.i_a[i] = spatial_inertia(ws.mass[i], ws.moment[i], ws.rot_inertia[i]);
    ws.p_a[i] = cross_force(ws.v[i], ws.i_a[i] * ws.v[i]);
  }

  // Pass 2, inwards: articulated inertias and bias forces.
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = chain.links[i];
    ws.u_vec[i] = ws.i_a[i] * ws.s[i];
    ws.d[i] = ws.s[i].dot(ws.u_vec[i]);
    ws.u[i] = tau[i] - joint_terms(l, q[i], qd[i]) - ws.s[i].dot(ws.p_a[i]);
    if (!(ws.d[i] > 0))
      throw std::domain_error("joint " + std::to_string(i + 1) +
                              " moves no inertia: the links beyond it are massless along its "
                              "motion, so its acceleration is undefined");
    if (i > 0) {
      const double inv_d = 1 / ws.d[i];
      const Matrix6d i_art = ws.i_a[i] - (inv_d * ws.u_vec[i]) * ws.u_vec[i].transpose();
      const Vector6d p_art = ws.p_a[i] + i_art * ws.c[i] + ws.u_vec[i] * (ws.u[i] * inv_d);
      ws.i_a[i - 1] += inertia_to_parent(ws.rot[i], ws.p_star[i], i_art);
      ws.p_a[i - 1] += force_to_parent(ws.rot[i], ws.p_star[i], p_art);
    }
  }

  // Pass 3, outwards: accelerations; gravity as the base accelerating up.
  Vector6d a_base;
  a_base << Vec3::Zero(), -chain.gravity;
  for (int i = 0; i < n; ++i) {
    const Vector6d a_prev = motion_to_child(ws.rot[i], ws.p_star[i], i == 0 ? a_base : ws.acc[i - 1]);
    const Vector6d a = a_prev + ws.c[i];
    qdd[i] = (ws.u[i] - ws.u_vec[i].dot(a)) / ws.d[i];
    ws.acc[i] = a + ws.s[i] * qdd[i];
  }
}

void forward_dynamics_crba(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                           VectorIn tau, VectorOut qdd) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  check_size("tau", tau.size(), n);
  check_size("qdd", qdd.size(), n);
  mass_matrix(chain, ws, q, ws.m);
  bias(chain, ws, q, qd, ws.tmp);
  ws.llt.compute(ws.m);
  if (ws.llt.info() != Eigen::Success)
    throw std::domain_error("the mass matrix is not positive definite at this q (a joint moves "
                            "no inertia), so the accelerations are undefined");
  qdd = tau - ws.tmp;
  ws.llt.solveInPlace(qdd);
}

const std::vector<Eigen::Isometry3d>& link_transforms(const Chain& chain, Workspace& ws,
                                                      VectorIn q) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  joint_kinematics(chain, ws, q.data());
  Mat3 r0 = Mat3::Identity();
  Vec3 o = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    o += r0 * (ws.rot[i] * ws.p_star[i]);  // A_i's translation, (a ct, a st, d)
    r0 = r0 * ws.rot[i];
    Eigen::Isometry3d& t = ws.transforms[i];
    t.linear() = r0;
    t.translation() = o;
    t.makeAffine();
  }
  return ws.transforms;
}

Eigen::Vector3d end_position(const Chain& chain, Workspace& ws, VectorIn q) {
  const auto& t = link_transforms(chain, ws, q);
  return t.empty() ? chain.end_point : Vec3(t.back() * chain.end_point);
}

double kinetic_energy(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  joint_kinematics(chain, ws, q.data());
  body_inertias(chain, ws);
  double kinetic = 0;
  Vector6d v = Vector6d::Zero();
  for (int i = 0; i < n; ++i) {
    v = motion_to_child(ws.rot[i], ws.p_star[i], v) +
        motion_subspace(chain.links[i], ws.axis[i], ws.p_star[i]) * qd[i];
    const Vec3 w = v.head<3>(), lin = v.tail<3>();
    // V' I V / 2 about o_i.
    kinetic += 0.5 * (w.dot(ws.rot_inertia[i] * w) + ws.mass[i] * lin.squaredNorm()) +
               lin.dot(w.cross(ws.moment[i]));
  }
  return kinetic;
}

double potential_energy(const Chain& chain, Workspace& ws, VectorIn q) {
  const auto& t = link_transforms(chain, ws, q);
  double potential = 0;
  for (int i = 0; i < chain.joints(); ++i) {
    const Link& l = chain.links[i];
    potential -= l.mass * chain.gravity.dot(t[i] * l.com);
    potential += 0.5 * l.spring * (q[i] - l.rest) * (q[i] - l.rest);
  }
  if (!t.empty()) potential -= chain.end_mass * chain.gravity.dot(t.back() * chain.end_point);
  return potential;
}

double energy(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd) {
  return kinetic_energy(chain, ws, q, qd) + potential_energy(chain, ws, q);
}

}  // namespace clyde::blocks::arm
