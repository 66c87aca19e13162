// The two derivations of derive.hpp over exact expressions: the table's
// entries and each joint's kinematics in GiNaC, the recursions over
// sparse_poly.hpp's polynomials. Every intermediate is expanded (a
// sparse_poly always is), so that cancellations happen as soon as they can
// (the products of sines and cosines would otherwise nest).
#include "blocks/arm/symbolic/derive.hpp"

#include "blocks/arm/symbolic/sparse_poly.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

namespace {

ex xp(const ex& e) { return e.expand(); }

Vec3 xp(const Vec3& v) { return {xp(v[0]), xp(v[1]), xp(v[2])}; }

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

// The recursions over sparse_poly.hpp's polynomials rather than GiNaC
// expressions: GiNaC's expand() of every product took 0.6 to 0.8 s of
// Newton-Euler's six links, the polynomials take 35 ms.
using PVec = std::array<Poly, 3>;
using PMat = std::array<PVec, 3>;

PVec padd(const PVec& a, const PVec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
PVec pscale(const Poly& k, const PVec& a) { return {k * a[0], k * a[1], k * a[2]}; }
PVec pcross(const PVec& a, const PVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Poly pdot(const PVec& a, const PVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
PVec pmul(const PMat& m, const PVec& v) { return {pdot(m[0], v), pdot(m[1], v), pdot(m[2], v)}; }
PVec pmul_t(const PMat& m, const PVec& v) {  // m' v
  PVec out;
  for (int j = 0; j < 3; ++j) out[j] = m[0][j] * v[0] + m[1][j] * v[1] + m[2][j] * v[2];
  return out;
}

// The atoms of a chain's derivation: the joint variables, then every atom
// of the table's entries (kinematics as kinematics() builds them).
struct Ring {
  Atoms atoms;
  std::vector<std::pair<std::size_t, std::size_t>> cs;  // (c_i, s_i)
  std::size_t w = 0;
  Poly of(const ex& e) const { return from_ex(e, atoms); }
  PVec of(const Vec3& v) const { return {of(v[0]), of(v[1]), of(v[2])}; }
  PMat of(const Mat3& m) const { return {of(m[0]), of(m[1]), of(m[2])}; }
  Poly reduce(const Poly& p) const { return p.reduce_sine_squares(cs); }
  PVec reduce(const PVec& v) const { return {reduce(v[0]), reduce(v[1]), reduce(v[2])}; }
  std::size_t index(const ex& atom) const { return static_cast<std::size_t>(atoms.index(atom)); }
};

Ring ring_of(const SymChain& ch, const std::vector<JointKinematics>& k) {
  const int n = ch.joints();
  const auto nn = static_cast<std::size_t>(n);
  Ring r;
  for (int i = 1; i <= n; ++i) {
    const JointSymbols& js = joint(i);
    for (const ex& s : {ex(js.c), ex(js.s), ex(js.q), ex(js.qd), ex(js.qdd)}) r.atoms.add(s);
  }
  auto collect = [&](const Vec3& v) {
    for (const ex& e : v) r.atoms.collect(e);
  };
  for (std::size_t i = 0; i < nn; ++i) {
    const SymLink& l = ch.links[i];
    for (const Vec3& row : k[i].rot) collect(row);
    collect(k[i].p_star);
    collect(k[i].axis);
    collect(l.com);
    for (const Vec3& row : l.inertia) collect(row);
    for (const ex& e : {l.mass, l.friction, l.damper, l.spring, l.rest}) r.atoms.collect(e);
  }
  collect(ch.gravity);
  collect(ch.end_point);
  r.atoms.collect(ch.end_mass);
  r.w = r.atoms.size();
  for (int i = 1; i <= n; ++i) r.cs.emplace_back(r.index(joint(i).c), r.index(joint(i).s));

  return r;
}

struct PJoint {
  PMat rot;
  PVec p_star, axis;
};

std::vector<PJoint> of(const Ring& r, const std::vector<JointKinematics>& k) {
  std::vector<PJoint> pk;
  for (const JointKinematics& j : k) pk.push_back({r.of(j.rot), r.of(j.p_star), r.of(j.axis)});
  return pk;
}

PMat pmul(const PMat& a, const PMat& b) {
  PMat out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return out;
}

// d/dq_i of a polynomial in c_i, s_i (and q_i itself, for a prismatic joint).
Poly diff_q(const Poly& e, const Ring& r, int i) {
  const JointSymbols& js = joint(i);
  const Poly c = r.of(js.c), s = r.of(js.s);
  return c * e.derivative(r.index(js.s)) - s * e.derivative(r.index(js.c)) + e.derivative(r.index(js.q));
}

Dynamics newton_euler(const SymChain& ch) {
  const int n = ch.joints();
  const auto nn = static_cast<std::size_t>(n);
  std::vector<JointKinematics> k;
  for (int i = 0; i < n; ++i) k.push_back(kinematics(ch.links[static_cast<std::size_t>(i)], i + 1));
  const Ring r = ring_of(ch, k);

  const std::vector<PJoint> pk = of(r, k);
  const Poly zero(r.w);
  const PVec z{zero, zero, Poly::constant(r.w, 1)};
  std::vector<PVec> F(nn), N(nn), vd_all(nn), w_all(nn), wd_all(nn);
  PVec w{zero, zero, zero}, wd{zero, zero, zero};
  PVec vd = r.of(ch.gravity);  // gravity as an upward acceleration of the base
  for (Poly& p : vd) p = -p;
  for (std::size_t i = 0; i < nn; ++i) {
    const SymLink& l = ch.links[i];
    const PJoint& j = pk[i];
    const JointSymbols& js = joint(static_cast<int>(i) + 1);
    const Poly qd = r.of(js.qd), qdd = r.of(js.qdd);
    PVec w1, wd1, vd1;
    if (!l.prismatic) {
      w1 = pmul_t(j.rot, padd(w, pscale(qd, z)));                                     // 2-1
      wd1 = pmul_t(j.rot, padd(padd(wd, pscale(qdd, z)), pscale(qd, pcross(w, z))));  // 2-3
      vd1 = padd(padd(pcross(wd1, j.p_star), pcross(w1, pcross(w1, j.p_star))), pmul_t(j.rot, vd));  // 2-5
    } else {
      w1 = pmul_t(j.rot, w);    // 2-2
      wd1 = pmul_t(j.rot, wd);  // 2-4
      vd1 = padd(padd(pmul_t(j.rot, padd(pscale(qdd, z), vd)), pcross(wd1, j.p_star)),
                 padd(pscale(qd.scaled(2), pcross(w1, j.axis)), pcross(w1, pcross(w1, j.p_star))));  // 2-6
    }
    // sin^2 q_i -> 1 - cos^2 q_i at every link: the rotations make
    // c_i^2 + s_i^2 pairs that would otherwise grow through the later links.
    w1 = r.reduce(w1);
    wd1 = r.reduce(wd1);
    vd1 = r.reduce(vd1);
    const PVec com = r.of(l.com);
    const PMat inertia = r.of(l.inertia);
    const PVec ac = padd(padd(pcross(wd1, com), pcross(w1, pcross(w1, com))), vd1);  // 2-7
    F[i] = r.reduce(pscale(r.of(l.mass), ac));                                        // 2-8
    N[i] = r.reduce(padd(pmul(inertia, wd1), pcross(w1, pmul(inertia, w1))));        // 2-9
    w = w1;
    wd = wd1;
    vd = vd1;
    w_all[i] = w1;
    wd_all[i] = wd1;
    vd_all[i] = vd1;
  }
  std::vector<Poly> tau(nn);
  PVec f{zero, zero, zero}, nm{zero, zero, zero};
  for (std::size_t u = nn; u-- > 0;) {
    const SymLink& l = ch.links[u];
    const PJoint& j = pk[u];
    PVec f1 = F[u];
    PVec n1 = padd(N[u], pcross(padd(j.p_star, r.of(l.com)), F[u]));
    if (u == nn - 1 && !ch.end_mass.is_zero()) {
      const PVec pe = r.of(ch.end_point);
      const PVec ae = padd(padd(pcross(wd_all[u], pe), pcross(w_all[u], pcross(w_all[u], pe))), vd_all[u]);
      const PVec fe = pscale(r.of(ch.end_mass), ae);
      f1 = padd(f1, fe);
      n1 = padd(n1, pcross(padd(j.p_star, pe), fe));
    }
    if (u < nn - 1) {
      const PJoint& next = pk[u + 1];
      const PVec rf = pmul(next.rot, f);                        // f_(i+1) in frame i
      f1 = padd(f1, rf);                                        // 2-10
      n1 = padd(n1, padd(pmul(next.rot, nm), pcross(j.p_star, rf)));  // 2-11
    }
    f = r.reduce(f1);
    nm = r.reduce(n1);
    tau[u] = r.reduce(pdot(l.prismatic ? f : nm, j.axis) +
                      r.of(joint_terms(l, static_cast<int>(u) + 1)));  // 2-12, 2-13
  }
  Dynamics out;
  out.n = n;
  out.m.resize(nn * nn);
  out.q.resize(nn);
  for (std::size_t i = 0; i < nn; ++i) {
    Poly rest = tau[i];
    for (std::size_t jj = 0; jj < nn; ++jj) {
      const std::size_t qdd = r.index(joint(static_cast<int>(jj) + 1).qdd);
      out.m[i * nn + jj] = to_ex(tau[i].coefficient(qdd, 1), r.atoms);
      rest = rest.coefficient(qdd, 0);
    }
    out.q[i] = to_ex(rest, r.atoms);
  }
  return out;
}

Dynamics lagrange_euler(const SymChain& ch) {
  const int n = ch.joints();
  const auto nn = static_cast<std::size_t>(n);
  std::vector<JointKinematics> k;
  for (int i = 0; i < n; ++i) k.push_back(kinematics(ch.links[static_cast<std::size_t>(i)], i + 1));
  const Ring r = ring_of(ch, k);
  const std::vector<PJoint> pk = of(r, k);
  const Poly zero(r.w), one = Poly::constant(r.w, 1), half = Poly::constant(r.w, cln::cl_RA(1) / 2);
  const PVec z{zero, zero, one};
  const PVec gravity = r.of(ch.gravity);
  Poly kinetic = zero, potential = zero;
  PVec w{zero, zero, zero}, v{zero, zero, zero}, o{zero, zero, zero};
  PMat r0{PVec{one, zero, zero}, PVec{zero, one, zero}, PVec{zero, zero, one}};
  for (std::size_t i = 0; i < nn; ++i) {
    const SymLink& l = ch.links[i];
    const PJoint& j = pk[i];
    const JointSymbols& js = joint(static_cast<int>(i) + 1);
    const Poly qd = r.of(js.qd);
    if (!l.prismatic) {
      w = pmul_t(j.rot, padd(w, pscale(qd, z)));
      v = padd(pcross(w, j.p_star), pmul_t(j.rot, v));
    } else {
      w = pmul_t(j.rot, w);
      v = padd(pmul_t(j.rot, padd(v, pscale(qd, z))), pcross(w, j.p_star));
    }
    w = r.reduce(w);
    v = r.reduce(v);
    r0 = pmul(r0, j.rot);
    for (PVec& row : r0) row = r.reduce(row);
    o = r.reduce(padd(o, pmul(r0, j.p_star)));
    const PVec com = r.of(l.com);
    const PVec vc = padd(v, pcross(w, com));
    const Poly mass = r.of(l.mass);
    kinetic = kinetic + half * (mass * pdot(vc, vc) + pdot(w, pmul(r.of(l.inertia), w)));  // 2-16
    potential = potential - mass * pdot(gravity, padd(o, pmul(r0, com)));               // 2-17
    potential = potential + r.of(l.spring * GiNaC::pow(js.q - l.rest, 2) / 2);
    if (i == nn - 1 && !ch.end_mass.is_zero()) {
      const PVec pe = r.of(ch.end_point);
      const PVec ve = padd(v, pcross(w, pe));
      const Poly me = r.of(ch.end_mass);
      kinetic = kinetic + half * me * pdot(ve, ve);
      potential = potential - me * pdot(gravity, padd(o, pmul(r0, pe)));
    }
    kinetic = r.reduce(kinetic);
    potential = r.reduce(potential);
  }
  Dynamics out;
  out.n = n;
  out.m.resize(nn * nn);
  out.h.resize(nn * nn);
  out.c.resize(nn);
  out.q.resize(nn);
  for (std::size_t i = 0; i < nn; ++i) {
    const int ji = static_cast<int>(i) + 1;
    const Poly dk = kinetic.derivative(r.index(joint(ji).qd));
    Poly qi = zero;
    for (std::size_t jj = 0; jj < nn; ++jj) {
      const int jn = static_cast<int>(jj) + 1;
      const Poly m = r.reduce(dk.derivative(r.index(joint(jn).qd)));  // 2-19
      const Poly h = r.reduce(diff_q(dk, r, jn));                     // 2-20
      out.m[i * nn + jj] = to_ex(m, r.atoms);
      out.h[i * nn + jj] = to_ex(h, r.atoms);
      qi = qi + h * r.of(joint(jn).qd);
    }
    const SymLink& l = ch.links[i];
    // 2-21; the spring is in P already, so only friction and damper here.
    const Poly c = r.reduce(diff_q(potential, r, ji) - diff_q(kinetic, r, ji) +
                            r.of((l.friction + l.damper) * joint(ji).qd));
    out.c[i] = to_ex(c, r.atoms);
    out.q[i] = to_ex(r.reduce(qi + c), r.atoms);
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
