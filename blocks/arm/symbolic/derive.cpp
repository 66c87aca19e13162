// The two derivations of derive.hpp over exact expressions. Every
// intermediate vector is expanded, so that cancellations happen as soon as
// they can (the products of sines and cosines would otherwise nest).
#include "blocks/arm/symbolic/derive.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

namespace {

ex xp(const ex& e) { return e.expand(); }

Vec3 xp(const Vec3& v) { return {xp(v[0]), xp(v[1]), xp(v[2])}; }
// reduce_trig of each component (sin^2 q_i -> 1 - cos^2 q_i).
Vec3 reduce(const Vec3& v, int n) { return {reduce_trig(v[0], n), reduce_trig(v[1], n), reduce_trig(v[2], n)}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const ex& k, const Vec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 mul(const Mat3& m, const Vec3& v) {
  return {dot(m[0], v), dot(m[1], v), dot(m[2], v)};
}
Vec3 mul_t(const Mat3& m, const Vec3& v) {  // m' v
  Vec3 out;
  for (int j = 0; j < 3; ++j) out[j] = m[0][j] * v[0] + m[1][j] * v[1] + m[2][j] * v[2];
  return out;
}
Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = xp(a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]);
  return out;
}

// Joint i's kinematics in frame i (1-based i): R = ^(i-1)R_i, p* = o_i -
// o_(i-1) and the joint axis z_(i-1), both in frame i.
struct JointKinematics {
  Mat3 rot;
  Vec3 p_star, axis;
};

JointKinematics kinematics(const SymLink& l, int i) {
  const JointSymbols& js = joint(i);
  ex ct = GiNaC::cos(l.theta), st = GiNaC::sin(l.theta), d = l.d;
  if (l.prismatic) {
    d = d + js.q;
  } else {
    // cos(theta + q), sin(theta + q) in c_i, s_i: only c_i, s_i carry q_i.
    const ex c = ct * js.c - st * js.s, s = st * js.c + ct * js.s;
    ct = xp(c);
    st = xp(s);
  }
  const ex ca = GiNaC::cos(l.alpha), sa = GiNaC::sin(l.alpha);
  JointKinematics k;
  k.rot = {Vec3{ct, -ca * st, sa * st}, Vec3{st, ca * ct, -sa * ct}, Vec3{0, sa, ca}};
  for (auto& row : k.rot) row = xp(row);
  k.p_star = xp(Vec3{l.a, d * sa, d * ca});
  k.axis = {0, sa, ca};
  return k;
}

ex joint_terms(const SymLink& l, int i) {
  const JointSymbols& js = joint(i);
  return (l.friction + l.damper) * js.qd + l.spring * (js.q - l.rest);
}

// d/dq_i of an expression in c_i, s_i (and q_i itself, for a prismatic joint).
ex diff_q(const ex& e, int i) {
  const JointSymbols& js = joint(i);
  return xp(-js.s * e.diff(js.c) + js.c * e.diff(js.s) + e.diff(js.q));
}

Dynamics newton_euler(const SymChain& ch) {
  const int n = ch.joints();
  std::vector<JointKinematics> k;
  for (int i = 0; i < n; ++i) k.push_back(kinematics(ch.links[static_cast<std::size_t>(i)], i + 1));
  std::vector<Vec3> F(static_cast<std::size_t>(n)), N(static_cast<std::size_t>(n)),
      vd_all(static_cast<std::size_t>(n)), w_all(static_cast<std::size_t>(n)),
      wd_all(static_cast<std::size_t>(n));
  Vec3 w{0, 0, 0}, wd{0, 0, 0};
  Vec3 vd = scale(-1, ch.gravity);  // gravity as an upward acceleration of the base
  for (int i = 0; i < n; ++i) {
    const SymLink& l = ch.links[static_cast<std::size_t>(i)];
    const JointKinematics& j = k[static_cast<std::size_t>(i)];
    const JointSymbols& js = joint(i + 1);
    const Vec3 z{0, 0, 1};
    Vec3 w1, wd1, vd1;
    if (!l.prismatic) {
      w1 = xp(mul_t(j.rot, add(w, scale(js.qd, z))));                                   // 2-1
      wd1 = xp(mul_t(j.rot, add(add(wd, scale(js.qdd, z)), scale(js.qd, cross(w, z)))));  // 2-3
      vd1 = xp(add(add(cross(wd1, j.p_star), cross(w1, cross(w1, j.p_star))),
                       mul_t(j.rot, vd)));  // 2-5
    } else {
      w1 = xp(mul_t(j.rot, w));    // 2-2
      wd1 = xp(mul_t(j.rot, wd));  // 2-4
      const Vec3 axis = j.axis;        // z_(i-1) in frame i
      vd1 = xp(add(add(mul_t(j.rot, add(scale(js.qdd, z), vd)), cross(wd1, j.p_star)),
                       add(scale(2 * js.qd, cross(w1, axis)), cross(w1, cross(w1, j.p_star)))));  // 2-6
    }
    // sin^2 q_i -> 1 - cos^2 q_i at every link: the rotations make
    // c_i^2 + s_i^2 pairs that would otherwise grow through the later links
    // (five links: 2.1 s to 0.4 s).
    w1 = reduce(w1, n);
    wd1 = reduce(wd1, n);
    vd1 = reduce(vd1, n);
    const Vec3 ac = xp(add(add(cross(wd1, l.com), cross(w1, cross(w1, l.com))), vd1));  // 2-7
    F[static_cast<std::size_t>(i)] = reduce(scale(l.mass, ac), n);                              // 2-8
    N[static_cast<std::size_t>(i)] =
        reduce(add(mul(l.inertia, wd1), cross(w1, mul(l.inertia, w1))), n);  // 2-9
    w = w1;
    wd = wd1;
    vd = vd1;
    w_all[static_cast<std::size_t>(i)] = w1;
    wd_all[static_cast<std::size_t>(i)] = wd1;
    vd_all[static_cast<std::size_t>(i)] = vd1;
  }
  Dynamics out;
  out.n = n;
  std::vector<ex> tau(static_cast<std::size_t>(n));
  Vec3 f{0, 0, 0}, nm{0, 0, 0};
  for (int i = n - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    const SymLink& l = ch.links[u];
    const JointKinematics& j = k[u];
    Vec3 f1 = F[u];
    Vec3 n1 = add(N[u], cross(add(j.p_star, l.com), F[u]));
    if (i == n - 1 && !ch.end_mass.is_zero()) {
      const Vec3& pe = ch.end_point;
      const Vec3 ae = add(add(cross(wd_all[u], pe), cross(w_all[u], cross(w_all[u], pe))), vd_all[u]);
      const Vec3 fe = scale(ch.end_mass, ae);
      f1 = add(f1, fe);
      n1 = add(n1, cross(add(j.p_star, pe), fe));
    }
    if (i < n - 1) {
      const JointKinematics& next = k[u + 1];
      const Vec3 rf = mul(next.rot, f);  // f_(i+1) in frame i
      f1 = add(f1, rf);                                                      // 2-10
      n1 = add(n1, add(mul(next.rot, nm), cross(j.p_star, rf)));             // 2-11
    }
    f = reduce(f1, n);
    nm = reduce(n1, n);
    tau[u] = xp(dot(l.prismatic ? f : nm, j.axis) + joint_terms(l, i + 1));  // 2-12, 2-13
  }
  out.m.resize(static_cast<std::size_t>(n * n));
  out.q.resize(static_cast<std::size_t>(n));
  GiNaC::exmap zero_qdd;
  for (int j = 0; j < n; ++j) zero_qdd[joint(j + 1).qdd] = 0;
  for (int i = 0; i < n; ++i) {
    const ex& t = tau[static_cast<std::size_t>(i)];
    for (int j = 0; j < n; ++j)
      out.m[static_cast<std::size_t>(i * n + j)] = reduce_trig(t.coeff(joint(j + 1).qdd, 1), n);
    out.q[static_cast<std::size_t>(i)] = reduce_trig(t.subs(zero_qdd), n);
  }
  return out;
}

Dynamics lagrange_euler(const SymChain& ch) {
  const int n = ch.joints();
  ex kinetic = 0, potential = 0;
  Vec3 w{0, 0, 0}, v{0, 0, 0}, o{0, 0, 0};
  Mat3 r0{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  for (int i = 0; i < n; ++i) {
    const SymLink& l = ch.links[static_cast<std::size_t>(i)];
    const JointKinematics j = kinematics(l, i + 1);
    const JointSymbols& js = joint(i + 1);
    const Vec3 z{0, 0, 1};
    if (!l.prismatic) {
      w = xp(mul_t(j.rot, add(w, scale(js.qd, z))));
      v = xp(add(cross(w, j.p_star), mul_t(j.rot, v)));
    } else {
      w = xp(mul_t(j.rot, w));
      v = xp(add(mul_t(j.rot, add(v, scale(js.qd, z))), cross(w, j.p_star)));
    }
    w = reduce(w, n);
    v = reduce(v, n);
    r0 = mul(r0, j.rot);
    o = xp(add(o, mul(r0, j.p_star)));
    const Vec3 vc = xp(add(v, cross(w, l.com)));
    kinetic += xp(l.mass * dot(vc, vc) / 2 + dot(w, mul(l.inertia, w)) / 2);  // 2-16
    potential += xp(-l.mass * dot(ch.gravity, add(o, mul(r0, l.com))));      // 2-17
    potential += xp(l.spring * GiNaC::pow(js.q - l.rest, 2) / 2);
    if (i == n - 1 && !ch.end_mass.is_zero()) {
      const Vec3 ve = xp(add(v, cross(w, ch.end_point)));
      kinetic += xp(ch.end_mass * dot(ve, ve) / 2);
      potential += xp(-ch.end_mass * dot(ch.gravity, add(o, mul(r0, ch.end_point))));
    }
  }
  kinetic = reduce_trig(kinetic, n);
  potential = reduce_trig(potential, n);
  Dynamics out;
  out.n = n;
  const auto nn = static_cast<std::size_t>(n);
  out.m.resize(nn * nn);
  out.h.resize(nn * nn);
  out.c.resize(nn);
  out.q.resize(nn);
  for (int i = 0; i < n; ++i) {
    const ex dk = kinetic.diff(joint(i + 1).qd);
    ex qi = 0;
    for (int j = 0; j < n; ++j) {
      const auto ij = static_cast<std::size_t>(i * n + j);
      out.m[ij] = reduce_trig(dk.diff(joint(j + 1).qd), n);  // 2-19
      out.h[ij] = reduce_trig(diff_q(dk, j + 1), n);        // 2-20
      qi += out.h[ij] * joint(j + 1).qd;
    }
    const SymLink& l = ch.links[static_cast<std::size_t>(i)];
    const ex spring_free = potential;  // the spring's part comes with joint_terms below
    ex c = -diff_q(kinetic, i + 1) + diff_q(spring_free, i + 1);                    // 2-21
    c += (l.friction + l.damper) * joint(i + 1).qd;  // the spring is in P already
    out.c[static_cast<std::size_t>(i)] = reduce_trig(c, n);
    out.q[static_cast<std::size_t>(i)] = reduce_trig(qi + c, n);
  }
  return out;
}

}  // namespace

ex reduce_trig(const ex& e, int joints) {
  ex r = e.expand();
  for (int j = 1; j <= joints; ++j) {
    const JointSymbols& js = joint(j);
    const int deg = r.degree(js.s);
    if (deg < 2) continue;
    ex out = 0;
    for (int k = 0; k <= deg; ++k) {
      const ex ck = r.coeff(js.s, k);
      if (ck.is_zero()) continue;
      out += ck * (k % 2 ? ex(js.s) : ex(1)) * GiNaC::pow(1 - GiNaC::pow(js.c, 2), k / 2);
    }
    r = out.expand();
  }
  return r;
}

Dynamics derive(const SymChain& chain, Method method) {
  return method == Method::NewtonEuler ? newton_euler(chain) : lagrange_euler(chain);
}

}  // namespace clyde::blocks::arm::symbolic
