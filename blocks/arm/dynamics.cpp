// The dynamics algorithms over (chain, workspace, q, qd, ...). Newton-Euler
// follows the thesis's eqs. 2-1..2-13 vector by vector; the mass matrix and
// forward dynamics use spatial (6-d) vectors in each link's own frame.
#include "blocks/arm/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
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

// The checks are inline and their messages out of line: a right-hand side
// of a small arm pays a comparison for each.
[[noreturn, gnu::noinline]] void workspace_error(const Chain& chain, const Workspace& ws) {
  throw std::invalid_argument("the workspace is for " + joints_text(ws.n) + "; the chain has " +
                              joints_text(chain.joints()) + " (make it with Workspace(chain))");
}

inline void check_workspace(const Chain& chain, const Workspace& ws) {
  if (ws.n != chain.joints()) [[unlikely]]
    workspace_error(chain, ws);
}

[[noreturn, gnu::noinline]] void size_error(const char* name, Eigen::Index size, int n) {
  throw std::invalid_argument(std::string(name) + " has " + std::to_string(size) +
                              (size == 1 ? " entry" : " entries") + "; the chain has " +
                              joints_text(n));
}

inline void check_size(const char* name, Eigen::Index size, int n) {
  if (size != n) [[unlikely]]
    size_error(name, size, n);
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

// --- joint frames ------------------------------------------------------------------
//
// From joint frame i-1 to joint frame i (Workspace::joint_inertia) four
// steps: along x by a_(i-1) and about x by alpha_(i-1) (to DH frame i-1),
// about z by theta_i and along z by d_i. A motion vector goes to the child
// through them in that order; a force or an inertia to the parent in the
// reverse order. A step that an exact zero makes the identity is skipped,
// and a quarter-turn twist is a swap with a sign, so planar and
// axis-aligned chains multiply by no zeros.

// A twist's cosine and sine, exact where alpha is a multiple of pi/2.
void twist(double alpha, double& c, double& s) {
  constexpr double quarter = std::numbers::pi / 2;
  if (alpha == 0) c = 1, s = 0;
  else if (alpha == quarter) c = 0, s = 1;
  else if (alpha == -quarter) c = 0, s = -1;
  else if (alpha == 2 * quarter || alpha == -2 * quarter) c = -1, s = 0;
  else c = std::cos(alpha), s = std::sin(alpha);
}

// The planes a joint frame turns in: about z, (x, y); about x, (y, z).
constexpr int kAboutZ = 0, kAboutX = 1;

// A symmetric spatial inertia into the parent's axes, R I R' with R
// turning the planes (i, i+1) and (i+3, i+4) by [c -s; s c]: the rows of
// the turned planes against the two other columns, and the 4x4 block of
// the planes as three 2x2 blocks; the rest is left as it is, and the lower
// triangle mirrors the upper.
template <int I>
void inertia_turn(Matrix6d& m, double c, double s) {
  if (s == 0 && c == 1) return;
  constexpr int O = (I + 2) % 3;  // the axis turned about
  if (c == 0) {  // a quarter turn (s = +-1): R X R' = [x11 -x10; -x01 x00], no products
    for (int q : {O, O + 3})
      for (int k : {I, I + 3}) {
        const double x = m(k, q), y = m(k + 1, q);
        m(k, q) = m(q, k) = -s * y;
        m(k + 1, q) = m(q, k + 1) = s * x;
      }
    auto quarter = [&](int r, int t) {
      const double x00 = m(r, t), x01 = m(r, t + 1), x10 = m(r + 1, t), x11 = m(r + 1, t + 1);
      m(r, t) = x11;
      m(r, t + 1) = -x10;
      m(r + 1, t) = -x01;
      m(r + 1, t + 1) = x00;
    };
    quarter(I, I);
    quarter(I, I + 3);
    quarter(I + 3, I + 3);
    m.block<2, 2>(I + 3, I) = m.block<2, 2>(I, I + 3).transpose();
    return;
  }
  for (int q : {O, O + 3})
    for (int k : {I, I + 3}) {
      const double x = m(k, q), y = m(k + 1, q);
      m(k, q) = m(q, k) = c * x - s * y;
      m(k + 1, q) = m(q, k + 1) = s * x + c * y;
    }
  auto block = [&](int r, int t) {  // rows r, r+1; columns t, t+1: R X R'
    const double y00 = c * m(r, t) - s * m(r + 1, t), y01 = c * m(r, t + 1) - s * m(r + 1, t + 1);
    const double y10 = s * m(r, t) + c * m(r + 1, t), y11 = s * m(r, t + 1) + c * m(r + 1, t + 1);
    m(r, t) = c * y00 - s * y01;
    m(r, t + 1) = s * y00 + c * y01;
    m(r + 1, t) = c * y10 - s * y11;
    m(r + 1, t + 1) = s * y10 + c * y11;
  };
  block(I, I);
  block(I, I + 3);
  block(I + 3, I + 3);
  m.block<2, 2>(I + 3, I) = m.block<2, 2>(I, I + 3).transpose();
}

// A force into the parent's axes: R n, R f.
template <int I>
void force_turn(Vector6d& f, double c, double s) {
  if (s == 0 && c == 1) return;
  for (int k : {I, I + 3}) {
    const double x = f[k], y = f[k + 1];
    f[k] = c * x - s * y;
    f[k + 1] = s * x + c * y;
  }
}

// A motion vector into the child's axes: R' w, R' v.
template <int I>
void motion_turn(Vector6d& m, double c, double s) {
  if (s == 0 && c == 1) return;
  for (int k : {I, I + 3}) {
    const double x = m[k], y = m[k + 1];
    m[k] = c * x + s * y;
    m[k + 1] = c * y - s * x;
  }
}

// The origin moved by p = a e_axis: an inertia to the parent's origin,
// [A + px B' - B px - px C px, B + px C; ., C] (px = p x, with B the
// unshifted one), the skew matrix's two entries written out.
template <int Axis>
void inertia_shift(Matrix6d& m, double a) {
  if (a == 0) return;
  constexpr int u = (Axis + 1) % 3, w = (Axis + 2) % 3;  // px(u, w) = -a, px(w, u) = a
  // px B' has rows u = -a B(:, w)' and w = a B(:, u)' (row e is zero),
  // and B px = -(px B')'; px C px has only its (u, w) block.
  constexpr int e = Axis;
  const double bw[3] = {m(0, 3 + w), m(1, 3 + w), m(2, 3 + w)};
  const double bu[3] = {m(0, 3 + u), m(1, 3 + u), m(2, 3 + u)};
  const double aa = a * a;
  const double cuu = m(3 + u, 3 + u), cww = m(3 + w, 3 + w), cuw = m(3 + u, 3 + w);
  // A + px B' - B px - px C px, upper triangle by entries, then mirrored.
  m(u, u) += -2 * a * bw[u] + aa * cww;
  m(w, w) += 2 * a * bu[w] + aa * cuu;
  m(u, w) += -a * bw[w] + a * bu[u] - aa * cuw;
  m(e, u) += -a * bw[e];
  m(e, w) += a * bu[e];
  m(w, u) = m(u, w);
  m(u, e) = m(e, u);
  m(w, e) = m(e, w);
  // B + px C: rows u and w.
  for (int q = 0; q < 3; ++q) {
    const double cu = m(3 + u, 3 + q), cw = m(3 + w, 3 + q);
    m(u, 3 + q) -= a * cw;
    m(w, 3 + q) += a * cu;
    m(3 + q, u) = m(u, 3 + q);
    m(3 + q, w) = m(w, 3 + q);
  }
}

// A force to the parent's origin: n + p x f, for p = (0, 0, d) and (a, 0, 0).
void force_along_z(Vector6d& f, double d) {
  if (d == 0) return;
  f[0] -= d * f[4];
  f[1] += d * f[3];
}
void force_along_x(Vector6d& f, double a) {
  if (a == 0) return;
  f[1] -= a * f[5];
  f[2] += a * f[4];
}

// A motion vector at the child's origin: v - p x w.
void motion_along_z(Vector6d& m, double d) {
  if (d == 0) return;
  m[3] += d * m[1];
  m[4] -= d * m[0];
}
void motion_along_x(Vector6d& m, double a) {
  if (a == 0) return;
  m[4] += a * m[2];
  m[5] -= a * m[1];
}

// Joint frame i-1 (or the base, for i = 0) to joint frame i.
[[gnu::always_inline]] inline void motion_to_joint(const Chain& chain, const Workspace& ws, int i, Vector6d& m) {
  if (i > 0) {
    motion_along_x(m, chain.links[i - 1].a);
    motion_turn<kAboutX>(m, ws.cos_twist[i - 1], ws.sin_twist[i - 1]);
  }
  motion_turn<kAboutZ>(m, ws.cos_joint[i], ws.sin_joint[i]);
  motion_along_z(m, ws.offset[i]);
}

// Joint frame i to joint frame i-1 (i > 0): a force, and an inertia.
void force_to_parent_joint(const Chain& chain, const Workspace& ws, int i, Vector6d& f) {
  force_along_z(f, ws.offset[i]);
  force_turn<kAboutZ>(f, ws.cos_joint[i], ws.sin_joint[i]);
  force_turn<kAboutX>(f, ws.cos_twist[i - 1], ws.sin_twist[i - 1]);
  force_along_x(f, chain.links[i - 1].a);
}
void to_parent_joint(const Chain& chain, const Workspace& ws, int i, Matrix6d& in, Vector6d& f) {
  inertia_shift<2>(in, ws.offset[i]);
  inertia_turn<kAboutZ>(in, ws.cos_joint[i], ws.sin_joint[i]);
  inertia_turn<kAboutX>(in, ws.cos_twist[i - 1], ws.sin_twist[i - 1]);
  inertia_shift<0>(in, chain.links[i - 1].a);
  force_to_parent_joint(chain, ws, i, f);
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
  cos_twist.resize(size);
  sin_twist.resize(size);
  joint_inertia.resize(size);
  v.resize(size);
  c.resize(size);
  p_a.resize(size);
  u_vec.resize(size);
  acc.resize(size);
  i_a.resize(size);
  d.resize(size);
  u.resize(size);
  cos_joint.resize(size);
  sin_joint.resize(size);
  offset.resize(size);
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

void prepare_dynamics(const Chain& chain, Workspace& ws) {
  check_workspace(chain, ws);
  body_inertias(chain, ws);
  for (int i = 0; i < ws.n; ++i) {
    const Link& l = chain.links[i];
    twist(l.alpha, ws.cos_twist[i], ws.sin_twist[i]);
    // About o_i on frame i's axes, then to joint frame i: the reverse of
    // its steps to frame i (along x by a_i, about x by alpha_i).
    Matrix6d in = spatial_inertia(ws.mass[i], ws.moment[i], ws.rot_inertia[i]);
    inertia_turn<kAboutX>(in, ws.cos_twist[i], ws.sin_twist[i]);
    inertia_shift<0>(in, l.a);
    ws.joint_inertia[i] = in;
  }
}

void forward_dynamics(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd, VectorIn tau,
                      VectorOut qdd) {
  prepare_dynamics(chain, ws);
  forward_dynamics_prepared(chain, ws, q, qd, tau, qdd);
}

// Featherstone's three passes in the joint frames, where S is e_z (angular
// for a revolute joint, linear for a prismatic one): U is a column of I^A
// and D one of its entries.
void forward_dynamics_prepared(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                               VectorIn tau, VectorOut qdd) {
  const int n = chain.joints();
  check_workspace(chain, ws);
  check_size("q", q.size(), n);
  check_size("qd", qd.size(), n);
  check_size("tau", tau.size(), n);
  check_size("qdd", qdd.size(), n);
  // The workspace's arrays, once (stores through them cannot move them).
  Vector6d *const vel = ws.v.data(), *const c_all = ws.c.data(), *const p_a = ws.p_a.data();
  Vector6d *const u_all = ws.u_vec.data();
  Matrix6d* const i_all = ws.i_a.data();
  const Matrix6d* const body = ws.joint_inertia.data();
  double *const d_all = ws.d.data(), *const u_sc = ws.u.data();

  // Pass 1, outwards: the joint frames, velocities, velocity-product
  // accelerations c_i = v_i x S qd_i, and each body's bias force.
  for (int i = 0; i < n; ++i) {
    const Link& l = chain.links[i];
    const bool rev = revolute(l);
    const double theta = rev ? l.theta + q[i] : l.theta;
    ws.cos_joint[i] = std::cos(theta);
    ws.sin_joint[i] = std::sin(theta);
    ws.offset[i] = rev ? l.d : l.d + q[i];
    Vector6d v = Vector6d::Zero();  // the base does not move
    if (i > 0) {
      v = vel[i - 1];
      motion_to_joint(chain, ws, i, v);
    }
    const double r = qd[i];
    const int k = rev ? 2 : 5;
    v[k] += r;
    vel[i] = v;
    Vector6d& c = c_all[i];  // v x e_k r: zero but for entries 0, 1, 3, 4
    c[0] = rev ? v[1] * r : 0;
    c[1] = rev ? -v[0] * r : 0;
    c[2] = 0;
    c[3] = (rev ? v[4] : v[1]) * r;
    c[4] = -(rev ? v[3] : v[0]) * r;
    c[5] = 0;
    // I v; at the base joint v = e_k r, so I v is a column.
    p_a[i] = cross_force(v, i == 0 ? Vector6d(body[0].col(k) * r) : Vector6d(body[i] * v));
  }

  // Pass 2, inwards: articulated inertias (the tip's is its own; each
  // child sets its parent's) and bias forces.
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = chain.links[i];
    const int k = revolute(l) ? 2 : 5;
    const Matrix6d& i_a = i == n - 1 ? body[i] : i_all[i];
    // At the base joint only U = I^A e_k is needed; its child set it.
    const Vector6d u_vec = i == 0 && n > 1 ? u_all[0] : Vector6d(i_a.col(k));
    u_all[i] = u_vec;
    const double d = u_vec[k];
    d_all[i] = d;
    const double u = tau[i] - joint_terms(l, q[i], qd[i]) - p_a[i][k];
    u_sc[i] = u;
    if (!(d > 0))
      throw std::domain_error("joint " + std::to_string(i + 1) +
                              " moves no inertia: the links beyond it are massless along its "
                              "motion, so its acceleration is undefined");
    if (i > 0) {
      const double inv_d = 1 / d;
      const Vector6d& c = c_all[i];
      // p^A + I^a c + U u / D, with I^a = I^A - U U' / D, I^a c = I^A c -
      // U (U' c) / D and c's zeros left out.
      const double uc = u_vec[0] * c[0] + u_vec[1] * c[1] + u_vec[3] * c[3] + u_vec[4] * c[4];
      Vector6d p_art = p_a[i] + i_a.col(0) * c[0] + i_a.col(1) * c[1] + i_a.col(3) * c[3] +
                       i_a.col(4) * c[4] + u_vec * ((u - uc) * inv_d);
      if (i > 1) {
        Matrix6d i_art = i_a - (inv_d * u_vec) * u_vec.transpose();
        to_parent_joint(chain, ws, i, i_art, p_art);
        i_all[i - 1] = body[i - 1] + i_art;
      } else {
        // The base joint needs only U_0 = I^A_0 e_k of its articulated
        // inertia: X' I^a X e_k, one column, not the whole transform.
        Vector6d e = Vector6d::Zero();
        const int k0 = revolute(chain.links[0]) ? 2 : 5;
        e[k0] = 1;
        motion_to_joint(chain, ws, 1, e);
        Vector6d col = i_a * e - u_vec * (u_vec.dot(e) * inv_d);
        force_to_parent_joint(chain, ws, 1, col);
        u_all[0] = body[0].col(k0) + col;
        // Of the bias force only its e_k part counts, (X' p) . e_k = p . X e_k.
        p_a[0][k0] += p_art.dot(e);
      }
      if (i > 1) p_a[i - 1] += p_art;
    }
  }

  // Pass 3, outwards: accelerations; gravity as the base accelerating up.
  Vector6d a;
  a.head<3>().setZero();
  a.tail<3>() = -chain.gravity;
  for (int i = 0; i < n; ++i) {
    const int k = revolute(chain.links[i]) ? 2 : 5;
    motion_to_joint(chain, ws, i, a);
    a += c_all[i];
    const double acc = (u_sc[i] - u_all[i].dot(a)) / d_all[i];
    qdd[i] = acc;
    a[k] += acc;
    ws.acc[i] = a;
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
