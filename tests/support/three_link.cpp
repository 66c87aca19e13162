// Three-link arm oracles: Newton-Euler written from eqs. 2-1..2-12 alone, and
// the repaired appendix formulas (MQValue) written from scripts/thesis/MQValue.t
// alone, so that a test comparing the two checks the thesis.
#include "tests/support/three_link.hpp"

#include <array>
#include <cmath>

namespace clyde::test {

ThreeLinkParams thesis_listing() {
  ThreeLinkParams p{};
  p.l1 = 0.3;
  p.l2 = 0.5;
  p.l3 = 0.4;
  p.m1 = 25;
  p.m2 = 5;
  p.m3 = 10;
  p.G = 9.801;
  p.I1x = 0.1875;
  p.I1y = 0;
  p.I1z = 0.1875;
  p.I2x = 0;
  p.I2y = 0.104;
  p.I2z = 0.104;
  p.I3x = 0;
  p.I3y = 0.133;
  p.I3z = 0.133;
  return p;
}

ThreeLinkParams thesis_figures() {
  ThreeLinkParams p{};
  p.l1 = 0.3;
  p.l2 = 0.5;
  p.l3 = 0.4;
  p.m1 = 5;
  p.m2 = 1;
  p.m3 = 0.5;
  p.G = 9.8;
  // Thin rods: link 1 stands on the vertical, which is its frame's y axis;
  // links 2 and 3 lie along their frames' x axes.
  p.I1x = p.m1 * p.l1 * p.l1 / 12;
  p.I1y = 0;
  p.I1z = p.I1x;
  p.I2x = 0;
  p.I2y = p.m2 * p.l2 * p.l2 / 12;
  p.I2z = p.I2y;
  p.I3x = 0;
  p.I3y = p.m3 * p.l3 * p.l3 / 12;
  p.I3z = p.I3y;
  return p;
}

namespace {

// Denavit-Hartenberg frames (section 2.3.2.1): A_i = Rz(theta_i) Tz(d_i)
// Tx(a_i) Rx(alpha_i), alpha = (pi/2, 0, 0). Link 1 is the vertical column
// (d1 = l1), so its frame's y axis is the vertical; links 2 and 3 reach
// a2 = l2, a3 = l3 along their x axes, horizontal at theta = 0.
struct Chain {
  std::array<double, 3> d, a, cos_alpha, sin_alpha;
  std::array<double, 3> mass;
  std::array<Mat3, 3> inertia;  // about the centre of mass, in frame i
  std::array<Vec3, 3> p_star;   // o_i - o_(i-1), in frame i
  std::array<Vec3, 3> s_bar;    // centre of mass - o_i, in frame i
};

Chain make_chain(const ThreeLinkParams& p) {
  Chain c;
  c.d = {p.l1, 0, 0};
  c.a = {0, p.l2, p.l3};
  c.cos_alpha = {0, 1, 1};  // exact values of cos(pi/2), cos(0)
  c.sin_alpha = {1, 0, 0};
  c.mass = {p.m1, p.m2, p.m3};
  c.inertia[0] = Vec3(p.I1x, p.I1y, p.I1z).asDiagonal();
  c.inertia[1] = Vec3(p.I2x, p.I2y, p.I2z).asDiagonal();
  c.inertia[2] = Vec3(p.I3x, p.I3y, p.I3z).asDiagonal();
  for (int i = 0; i < 3; ++i) {
    c.p_star[i] = Vec3(c.a[i], c.d[i] * c.sin_alpha[i], c.d[i] * c.cos_alpha[i]);
    c.s_bar[i] = -0.5 * c.p_star[i];  // mid-link
  }
  return c;
}

// R^(i-1)_i: the axes of frame i in frame i-1.
Mat3 rotation(const Chain& c, int i, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = c.cos_alpha[i], sa = c.sin_alpha[i];
  Mat3 r;
  r << ct, -st * ca, st * sa,
       st, ct * ca, -ct * sa,
       0, sa, ca;
  return r;
}

const Vec3 kZ0(0, 0, 1);

Vec3 torque(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd,
            const Vec3& qdd, double gravity) {
  const Chain c = make_chain(p);
  std::array<Mat3, 3> r;  // r[i] = R^(i-1)_i
  for (int i = 0; i < 3; ++i) r[i] = rotation(c, i, q[i]);

  // Forward recursion, i = 1..n, everything in frame i.
  std::array<Vec3, 3> w, wd, vd, acc, force, moment;
  Vec3 w_prev = Vec3::Zero(), wd_prev = Vec3::Zero();
  Vec3 vd_prev(0, 0, gravity);  // vdot_0 = G: the base accelerates upwards
  for (int i = 0; i < 3; ++i) {
    const Mat3 rt = r[i].transpose();  // R^i_(i-1)
    w[i] = rt * (w_prev + kZ0 * qd[i]);                                // eq. 2-1
    wd[i] = rt * (wd_prev + kZ0 * qdd[i] + w_prev.cross(kZ0 * qd[i]));  // eq. 2-2
    vd[i] = wd[i].cross(c.p_star[i]) +
            w[i].cross(w[i].cross(c.p_star[i])) + rt * vd_prev;        // eq. 2-3
    acc[i] = wd[i].cross(c.s_bar[i]) +
             w[i].cross(w[i].cross(c.s_bar[i])) + vd[i];               // eq. 2-4
    force[i] = c.mass[i] * acc[i];                                     // eq. 2-9
    // The Euler term of eq. 2-11 (printed I w; it is I wdot).
    moment[i] = c.inertia[i] * wd[i] + w[i].cross(c.inertia[i] * w[i]);
    w_prev = w[i];
    wd_prev = wd[i];
    vd_prev = vd[i];
  }

  // Backward recursion, i = n..1: f_i, n_i act on link i from link i-1 at
  // o_(i-1).
  Vec3 tau;
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();  // in frame i+1
  for (int i = 2; i >= 0; --i) {
    const Mat3 r_next = i == 2 ? Mat3::Identity() : r[i + 1];  // R^i_(i+1)
    const Vec3 f_next_here = r_next * f_next;
    const Vec3 f = f_next_here + force[i];                             // eq. 2-10
    // eq. 2-11; R^i_(i+1) (p* x f) with p* in frame i+1 is p*_i x R f.
    const Vec3 n = r_next * n_next + c.p_star[i].cross(f_next_here) +
                   (c.p_star[i] + c.s_bar[i]).cross(force[i]) + moment[i];
    tau[i] = n.dot(r[i].transpose() * kZ0);                            // eq. 2-12, b = 0
    f_next = f;
    n_next = n;
  }
  return tau;
}

}  // namespace

Vec3 newton_euler_torque(const ThreeLinkParams& p, const Vec3& q,
                         const Vec3& qd, const Vec3& qdd) {
  return torque(p, q, qd, qdd, p.G);
}

Mat3 newton_euler_M(const ThreeLinkParams& p, const Vec3& q) {
  Mat3 m;
  for (int j = 0; j < 3; ++j)
    m.col(j) = torque(p, q, Vec3::Zero(), Vec3::Unit(j), 0.0);
  return m;
}

Vec3 newton_euler_Q(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd) {
  return torque(p, q, qd, Vec3::Zero(), p.G);
}

Mat3 gravity_stiffness(const ThreeLinkParams& p, const Vec3& q, double h) {
  Mat3 dQ;
  for (int j = 0; j < 3; ++j) {
    auto Q = [&](double x) {
      Vec3 qq = q;
      qq(j) = x;
      return newton_euler_Q(p, qq, Vec3::Zero());
    };
    dQ.col(j) = (Q(q(j) - 2 * h) - 8 * Q(q(j) - h) + 8 * Q(q(j) + h) - Q(q(j) + 2 * h)) / (12 * h);
  }
  return dQ;
}

double energy(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd) {
  const Chain c = make_chain(p);
  Mat3 r0 = Mat3::Identity();  // R^0_i
  Vec3 origin = Vec3::Zero();  // o_i in the base frame
  Vec3 w = Vec3::Zero(), v = Vec3::Zero();  // of frame i, in frame i
  double kinetic = 0, potential = 0;
  for (int i = 0; i < 3; ++i) {
    const Mat3 r = rotation(c, i, q[i]);
    const Mat3 rt = r.transpose();
    r0 = r0 * r;
    origin += r0 * c.p_star[i];
    w = rt * (w + kZ0 * qd[i]);
    v = rt * v + w.cross(c.p_star[i]);
    const Vec3 v_centre = v + w.cross(c.s_bar[i]);
    const Vec3 centre = origin + r0 * c.s_bar[i];
    kinetic += 0.5 * c.mass[i] * v_centre.squaredNorm() +
               0.5 * w.dot(c.inertia[i] * w);
    potential += c.mass[i] * p.G * centre.z();
  }
  return kinetic + potential;
}

ListingMQ listing_MQ(const ThreeLinkParams& p, const Vec3& q, const Vec3& qd) {
  // Names as in MQValue.t; `x^2` written x*x.
  const double theta2 = q[1], theta3 = q[2];
  const double thetadot1 = qd[0], thetadot2 = qd[1], thetadot3 = qd[2];
  const double l2 = p.l2, l3 = p.l3, m2 = p.m2, m3 = p.m3, G = p.G;
  const double I1Y = p.I1y, I2X = p.I2x, I2Y = p.I2y, I2Z = p.I2z;
  const double I3X = p.I3x, I3Y = p.I3y, I3Z = p.I3z;
  using std::cos;
  using std::sin;

  const double M111 = cos(2 * (theta2 + theta3)) * (m3 * l3 * l3 - 4 * I3X + 4 * I3Y);
  const double M112 =
      cos(2 * theta2) * (m2 * l2 * l2 + 4 * m3 * l2 * l2 - 4 * I2X + 4 * I2Y);
  const double M113 = 4 * cos(theta3) * m3 * l2 * l3 +
                      4 * cos(2 * theta2 + theta3) * m3 * l2 * l3 + m2 * l2 * l2;
  const double M114 = 4 * m3 * l2 * l2 + m3 * l3 * l3 + 8 * I1Y + 4 * I2X + 4 * I2Y +
                      4 * I3X + 4 * I3Y;
  const double M11 = (M111 + M112 + M113 + M114) / 8;
  const double M12 = 0;
  const double M13 = 0;
  const double M21 = 0;
  const double M22 = (cos(theta3) * l3 + l2) * m3 * l2 +
                     (m2 * l2 * l2 + m3 * l3 * l3) / 4 + I2Z + I3Z;
  const double M23 = (2 * cos(theta3) * m3 * l2 * l3 + m3 * l3 * l3 + 4 * I3Z) / 4;
  const double M31 = 0;
  const double M32 = (2 * cos(theta3) * m3 * l2 * l3 + m3 * l3 * l3 + 4 * I3Z) / 4;
  const double M33 = (m3 * l3 * l3 + 4 * I3Z) / 4;

  const double DETM = M11 * (M22 * M33 - M23 * M32) + M21 * (M32 * M13 - M12 * M33) +
                      M31 * (M12 * M23 - M22 * M13);
  const double MM11 = (M22 * M33 - M23 * M32) / DETM;
  const double MM12 = (M32 * M13 - M12 * M33) / DETM;
  const double MM13 = (M12 * M23 - M22 * M13) / DETM;
  const double MM21 = (M23 * M31 - M21 * M33) / DETM;
  const double MM22 = (M11 * M33 - M31 * M13) / DETM;
  const double MM23 = (M21 * M13 - M11 * M23) / DETM;
  const double MM31 = (M21 * M32 - M22 * M31) / DETM;
  const double MM32 = (M12 * M31 - M11 * M32) / DETM;
  const double MM33 = (M11 * M22 - M21 * M12) / DETM;

  const double Q11 = -sin(2 * (theta2 + theta3)) * thetadot1 * m3 * l3 * l3 *
                     (thetadot2 + thetadot3);
  const double Q12 = sin(2 * (theta2 + theta3)) * thetadot1 * 4 * (I3X - I3Y) *
                     (thetadot2 + thetadot3);
  const double Q13 = 2 * sin(2 * theta2 + theta3) * m3 * l2 * l3 * thetadot1 *
                     (-2 * thetadot2 - thetadot3);
  const double Q14 = sin(2 * theta2) * thetadot1 * thetadot2 *
                     (-l2 * l2 * (m2 + 4 * m3) + 4 * I2X - 4 * I2Y);
  const double Q15 = -2 * sin(theta3) * m3 * l2 * l3 * thetadot1 * thetadot3;
  const double Q1 = (Q11 + Q12 + Q13 + Q14 + Q15) / 4;

  const double Q21 = sin(2 * (theta2 + theta3)) * thetadot1 * thetadot1 *
                     (m3 * l3 * l3 - 4 * I3X + 4 * I3Y);
  const double Q22 = 4 * sin(2 * theta2 + theta3) * m3 * l2 * l3 * thetadot1 * thetadot1;
  const double Q23 = sin(2 * theta2) * thetadot1 * thetadot1 *
                     ((m2 + 4 * m3) * l2 * l2 - 4 * I2X + 4 * I2Y);
  const double Q24 = 4 * sin(theta3) * m3 * l2 * l3 * thetadot3 * (-2 * thetadot2 - thetadot3);
  const double Q25 = 4 * cos(theta2) * G * l2 * (m2 + 2 * m3) +
                     4 * cos(theta2 + theta3) * G * m3 * l3;
  const double Q2 = (Q21 + Q22 + Q23 + Q24 + Q25) / 8;

  const double Q31 = sin(2 * (theta2 + theta3)) * thetadot1 * thetadot1 *
                     (m3 * l3 * l3 - 4 * I3X + 4 * I3Y);
  const double Q32 = m3 * l3 * (2 * sin(2 * theta2 + theta3) * l2 * thetadot1 * thetadot1 +
                                4 * cos(theta2 + theta3) * G);
  const double Q33 = 2 * sin(theta3) * m3 * l2 * l3 *
                     (thetadot1 * thetadot1 + 2 * thetadot2 * thetadot2);
  const double Q3 = (Q31 + Q32 + Q33) / 8;

  ListingMQ out;
  out.M << M11, M12, M13, M21, M22, M23, M31, M32, M33;
  out.Minv << MM11, MM12, MM13, MM21, MM22, MM23, MM31, MM32, MM33;
  out.Q << Q1, Q2, Q3;
  return out;
}

void hand_coded_rhs(const ThreeLinkParams& p, const double torque[3],
                    const double y[6], double ydot[6]) {
  const double th2 = y[1], th3 = y[2];
  const double w1 = y[3], w2 = y[4], w3 = y[5];

  const double c2 = std::cos(th2), c3 = std::cos(th3), s3 = std::sin(th3);
  const double c23 = std::cos(th2 + th3);
  const double s22 = std::sin(2 * th2), c22 = std::cos(2 * th2);
  const double s223 = std::sin(2 * th2 + th3), c223 = std::cos(2 * th2 + th3);
  const double s2_23 = std::sin(2 * (th2 + th3)), c2_23 = std::cos(2 * (th2 + th3));

  // Parameter groups of the section 3.3.1 a) formulas.
  const double a3 = p.m3 * p.l3 * p.l3 - 4 * p.I3x + 4 * p.I3y;
  const double b2 = (p.m2 + 4 * p.m3) * p.l2 * p.l2 - 4 * p.I2x + 4 * p.I2y;
  const double k = p.m3 * p.l2 * p.l3;
  const double m3l3sq = p.m3 * p.l3 * p.l3;

  // M (eq. 2-14); M12 = M13 = 0.
  const double m11 = (a3 * c2_23 + b2 * c22 + 4 * k * (c3 + c223) + p.m2 * p.l2 * p.l2 +
                      4 * p.m3 * p.l2 * p.l2 + m3l3sq + 8 * p.I1y + 4 * p.I2x +
                      4 * p.I2y + 4 * p.I3x + 4 * p.I3y) / 8;
  const double m33 = m3l3sq / 4 + p.I3z;
  const double m23 = k * c3 / 2 + m33;
  const double m22 = k * c3 + p.m3 * p.l2 * p.l2 + (p.m2 * p.l2 * p.l2 + m3l3sq) / 4 +
                     p.I2z + p.I3z;

  // Q (eq. 2-14).
  const double w1sq = w1 * w1;
  const double q1 = -(a3 * (w2 + w3) * s2_23 + 2 * k * (2 * w2 + w3) * s223 +
                      b2 * w2 * s22 + 2 * k * w3 * s3) * w1 / 4;
  const double q2 = ((a3 * s2_23 + 4 * k * s223 + b2 * s22) * w1sq -
                     4 * k * (2 * w2 + w3) * w3 * s3 +
                     4 * p.G * (p.m3 * p.l3 * c23 + (p.m2 + 2 * p.m3) * p.l2 * c2)) / 8;
  const double q3 = ((a3 * s2_23 + 2 * k * s223) * w1sq + 2 * k * (w1sq + 2 * w2 * w2) * s3 +
                     4 * p.G * p.m3 * p.l3 * c23) / 8;

  // M is block diagonal: the waist decouples, the 2x2 block inverts directly.
  const double r1 = torque[0] - q1, r2 = torque[1] - q2, r3 = torque[2] - q3;
  const double det23 = m22 * m33 - m23 * m23;
  ydot[0] = w1;
  ydot[1] = w2;
  ydot[2] = w3;
  ydot[3] = r1 / m11;
  ydot[4] = (m33 * r2 - m23 * r3) / det23;
  ydot[5] = (m22 * r3 - m23 * r2) / det23;
}

}  // namespace clyde::test
