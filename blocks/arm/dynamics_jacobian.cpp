#include "blocks/arm/dynamics_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "interpreter/ops/dual.hpp"

namespace clyde::blocks::arm {

namespace {

// Directions a pass: the tangents of eight columns ride on one evaluation.
constexpr int kWidth = 8;
using Tangent = interp::ad::Dual<kWidth>;

// A 3-vector over any scalar (Eigen needs NumTraits for the dual numbers;
// these few operations are all Newton-Euler uses). Constants enter as T(x):
// the dual numbers have no mixed arithmetic with doubles.
template <class T>
struct V3 {
  T x{}, y{}, z{};
};
template <class T>
V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
V3<T> operator*(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
V3<T> constant(const Eigen::Vector3d& v) { return {T(v.x()), T(v.y()), T(v.z())}; }
// A constant matrix times a vector.
template <class T>
V3<T> times(const Eigen::Matrix3d& m, const V3<T>& a) {
  return {T(m(0, 0)) * a.x + T(m(0, 1)) * a.y + T(m(0, 2)) * a.z,
          T(m(1, 0)) * a.x + T(m(1, 1)) * a.y + T(m(1, 2)) * a.z,
          T(m(2, 0)) * a.x + T(m(2, 1)) * a.y + T(m(2, 2)) * a.z};
}

// R^(i-1)_i = Rot_z(theta) Rot_x(alpha), row by row, over T.
template <class T>
struct Rot {
  V3<T> r0, r1, r2;
  V3<T> apply(const V3<T>& a) const { return {dot(r0, a), dot(r1, a), dot(r2, a)}; }
  V3<T> apply_transposed(const V3<T>& a) const {
    return (a.x * r0) + (a.y * r1) + (a.z * r2);
  }
};

bool revolute(const Link& l) { return l.joint == Link::Joint::Revolute; }

// Joint i's rotation, axis z_(i-1) and p*_i (both in frame i), as
// joint_kinematics in dynamics.cpp computes them.
template <class T>
void kinematics(const Link& l, const T& qi, Rot<T>& r, V3<T>& axis, V3<T>& p) {
  using std::cos;
  using std::sin;
  const T theta = revolute(l) ? T(l.theta) + qi : T(l.theta);
  const T d = revolute(l) ? T(l.d) : T(l.d) + qi;
  const T ct = cos(theta), st = sin(theta);
  const T ca(std::cos(l.alpha)), sa(std::sin(l.alpha));
  r.r0 = {ct, T(0) - st * ca, st * sa};
  r.r1 = {st, ct * ca, T(0) - ct * sa};
  r.r2 = {T(0), sa, ca};
  axis = {T(0), sa, ca};
  p = {T(l.a), d * sa, d * ca};
}

// The joint torques of inverse_dynamics (joint terms included), over T:
// the same equations as newton_euler in dynamics.cpp, one by one.
template <class T>
void newton_euler(const Chain& chain, const T* q, const T* qd, const double* qdd, T* tau,
                  std::vector<Rot<T>>& rot, std::vector<V3<T>>& axis, std::vector<V3<T>>& p_star,
                  std::vector<V3<T>>& force, std::vector<V3<T>>& torque) {
  const int n = chain.joints();
  V3<T> w_prev{}, wd_prev{}, vd_prev = constant<T>(-chain.gravity);
  for (int i = 0; i < n; ++i) {
    const Link& l = chain.links[static_cast<size_t>(i)];
    Rot<T>& r = rot[static_cast<size_t>(i)];
    V3<T>& z = axis[static_cast<size_t>(i)];
    V3<T>& p = p_star[static_cast<size_t>(i)];
    kinematics(l, q[i], r, z, p);
    const T qdi = qd[i], qddi(qdd[i]);
    const V3<T> w_in = r.apply_transposed(w_prev), wd_in = r.apply_transposed(wd_prev),
                vd_in = r.apply_transposed(vd_prev);
    V3<T> w, wd, vd;
    if (revolute(l)) {
      w = w_in + qdi * z;                                       // eq. 2-1
      wd = wd_in + qddi * z + cross(w_in, qdi * z);             // eq. 2-2
      vd = cross(wd, p) + cross(w, cross(w, p)) + vd_in;        // eq. 2-3
    } else {
      w = w_in;                                                 // eq. 2-5
      wd = wd_in;                                               // eq. 2-6
      vd = vd_in + qddi * z + cross(wd, p) + T(2) * cross(w, qdi * z) + cross(w, cross(w, p));
    }
    const V3<T> s = constant<T>(l.com);
    const V3<T> a = cross(wd, s) + cross(w, cross(w, s)) + vd;  // eqs. 2-4, 2-8
    force[static_cast<size_t>(i)] = T(l.mass) * a;              // eq. 2-9
    torque[static_cast<size_t>(i)] = cross(p + s, force[static_cast<size_t>(i)]) + times(l.inertia, wd) +
                                     cross(w, times(l.inertia, w));
    if (i == n - 1 && chain.end_mass != 0) {
      const V3<T> e = constant<T>(chain.end_point);
      const V3<T> f_end = T(chain.end_mass) * (cross(wd, e) + cross(w, cross(w, e)) + vd);
      force[static_cast<size_t>(i)] = force[static_cast<size_t>(i)] + f_end;
      torque[static_cast<size_t>(i)] = torque[static_cast<size_t>(i)] + cross(p + e, f_end);
    }
    w_prev = w;
    wd_prev = wd;
    vd_prev = vd;
  }
  V3<T> f_next{}, n_next{};
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = chain.links[static_cast<size_t>(i)];
    const size_t k = static_cast<size_t>(i);
    const V3<T> f = f_next + force[k];                                    // eq. 2-10
    const V3<T> m = n_next + cross(p_star[k], f_next) + torque[k];        // eq. 2-11
    T t = revolute(l) ? dot(m, axis[k]) : dot(f, axis[k]);                // eqs. 2-12, 2-13
    t = t + T(l.friction + l.damper) * qd[i] + T(l.spring) * (q[i] - T(l.rest));
    tau[i] = t;
    f_next = rot[k].apply(f);
    n_next = rot[k].apply(m);
  }
}

}  // namespace

void forward_dynamics_jacobian(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                               VectorIn qdd, MatrixOut jac) {
  const int n = chain.joints();
  if (q.size() != n || qd.size() != n || qdd.size() != n || jac.rows() != n || jac.cols() != 3 * n)
    throw std::invalid_argument("forward_dynamics_jacobian: q, qd, qdd need " + std::to_string(n) +
                                " entries and jac " + std::to_string(n) + " x " +
                                std::to_string(3 * n));
  const size_t size = static_cast<size_t>(n);
  std::vector<Tangent> qt(size), qdt(size), tau(size);
  std::vector<Rot<Tangent>> rot(size);
  std::vector<V3<Tangent>> axis(size), p_star(size), force(size), torque(size);
  for (int i = 0; i < n; ++i) {
    qt[static_cast<size_t>(i)] = Tangent(q(i));
    qdt[static_cast<size_t>(i)] = Tangent(qd(i));
  }
  // dID/d(q, qd) at qdd held, kWidth columns a pass.
  Eigen::MatrixXd did(n, 2 * n);
  for (int first = 0; first < 2 * n; first += kWidth) {
    const int last = std::min(2 * n, first + kWidth);
    auto seed = [&](int col) -> Tangent& {
      return col < n ? qt[static_cast<size_t>(col)] : qdt[static_cast<size_t>(col - n)];
    };
    for (int c = first; c < last; ++c) seed(c).d[static_cast<size_t>(c - first)] = 1;
    newton_euler(chain, qt.data(), qdt.data(), qdd.data(), tau.data(), rot, axis, p_star, force, torque);
    for (int c = first; c < last; ++c) seed(c).d[static_cast<size_t>(c - first)] = 0;
    for (int i = 0; i < n; ++i)
      for (int c = first; c < last; ++c) did(i, c) = tau[static_cast<size_t>(i)].d[static_cast<size_t>(c - first)];
  }
  mass_matrix(chain, ws, q, ws.m);
  ws.llt.compute(ws.m);
  if (ws.llt.info() != Eigen::Success)
    throw std::domain_error("the mass matrix is not positive definite");
  jac.leftCols(2 * n) = -ws.llt.solve(did);
  jac.rightCols(n) = ws.llt.solve(Eigen::MatrixXd::Identity(n, n));
}

void end_position_jacobian(const Chain& chain, VectorIn q, MatrixOut jac) {
  const int n = chain.joints();
  if (q.size() != n || jac.rows() != 3 || jac.cols() != n)
    throw std::invalid_argument("end_position_jacobian: q needs " + std::to_string(n) +
                                " entries and jac 3 x " + std::to_string(n));
  std::vector<Tangent> qt(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) qt[static_cast<size_t>(i)] = Tangent(q(i));
  for (int first = 0; first < n; first += kWidth) {
    const int last = std::min(n, first + kWidth);
    for (int c = first; c < last; ++c) qt[static_cast<size_t>(c)].d[static_cast<size_t>(c - first)] = 1;
    // ^0T_n applied to the end point: from the last frame back to the base.
    V3<Tangent> x = constant<Tangent>(chain.end_point);
    for (int i = n - 1; i >= 0; --i) {
      Rot<Tangent> r;
      V3<Tangent> axis, p;
      kinematics(chain.links[static_cast<size_t>(i)], qt[static_cast<size_t>(i)], r, axis, p);
      x = r.apply(x + p);  // o_i = o_(i-1) + R p*_i, p* in frame i
    }
    for (int c = first; c < last; ++c) {
      const size_t k = static_cast<size_t>(c - first);
      jac(0, c) = x.x.d[k];
      jac(1, c) = x.y.d[k];
      jac(2, c) = x.z.d[k];
      qt[static_cast<size_t>(c)].d[k] = 0;
    }
  }
}

}  // namespace clyde::blocks::arm
