// Symbolic arm dynamics (blocks/arm/symbolic, issue 12): the thesis's
// closed forms recovered exactly, Newton-Euler against Lagrange-Euler, and
// the generated M and Q against the arm block's RNEA and CRBA.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/symbolic/coefficient_factor.hpp"
#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/emit.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "blocks/arm/symbolic/trig_form.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace clyde::blocks::arm::symbolic {
namespace {

using GiNaC::ex;

SymChain table(const std::string& text) {
  SymTable t = parse_sym_table(text, "test.dh");
  EXPECT_TRUE(t.ok()) << (t.errors.empty() ? "" : t.errors[0]);
  return t.chain;
}

ex sym(const SymChain& ch, const std::string& name) {
  for (const GiNaC::symbol& s : ch.parameters)
    if (s.get_name() == name) return s;
  ADD_FAILURE() << "no symbol " << name;
  return 0;
}

bool equal(const ex& a, const ex& b, int n) { return laurent(a - b, n).is_zero(); }

// Eqs. 2-22/2-23: Craig's two-link planar arm, point masses at the distal
// ends, gravity along -y.
const char* kTwoLink =
    "gravity 0 -g 0\n"
    "R l1 0 0 0 m1 0 0 0 0 0 0\n"
    "R l2 0 0 0 m2 0 0 0 0 0 0\n";

TEST(Dyngen, TwoLinkPointMassesGiveEquations2_22And2_23) {
  const SymChain ch = table(kTwoLink);
  const ex l1 = sym(ch, "l1"), l2 = sym(ch, "l2"), m1 = sym(ch, "m1"), m2 = sym(ch, "m2"),
           g = sym(ch, "g");
  const JointSymbols &j1 = joint(1), &j2 = joint(2);
  const ex C1 = j1.c, C2 = j2.c, S2 = j2.s, C12 = j1.c * j2.c - j1.s * j2.s;
  const ex tau1 = m2 * l2 * l2 * (j1.qdd + j2.qdd) + m2 * l1 * l2 * C2 * (2 * j1.qdd + j2.qdd) +
                  (m1 + m2) * l1 * l1 * j1.qdd - m2 * l1 * l2 * S2 * j2.qd * j2.qd -
                  2 * m2 * l1 * l2 * S2 * j1.qd * j2.qd + m2 * l2 * g * C12 + (m1 + m2) * l1 * g * C1;
  const ex tau2 = m2 * l1 * l2 * C2 * j1.qdd + m2 * l1 * l2 * S2 * j1.qd * j1.qd +
                  m2 * l2 * g * C12 + m2 * l2 * l2 * (j1.qdd + j2.qdd);
  for (Method method : {Method::NewtonEuler, Method::LagrangeEuler}) {
    const Dynamics d = derive(ch, method);
    const ex t1 = d.M(0, 0) * j1.qdd + d.M(0, 1) * j2.qdd + d.q[0];
    const ex t2 = d.M(1, 0) * j1.qdd + d.M(1, 1) * j2.qdd + d.q[1];
    EXPECT_TRUE(equal(t1, tau1, 2)) << t1;
    EXPECT_TRUE(equal(t2, tau2, 2)) << t2;
  }
  // Section 2.3.3.2 prints h(1,1) = -2 m2 l1 l2 q'2 S2, another split of the
  // velocity terms between H and C than 2-20 taken literally; the sum
  // H q' + C, which is Q, is the same (above).
  const Dynamics le = derive(ch, Method::LagrangeEuler);
  EXPECT_TRUE(equal(le.h[0], 0, 2)) << le.h[0];
  EXPECT_TRUE(equal(le.h[1], -m2 * l1 * l2 * S2 * (2 * j1.qd + j2.qd), 2)) << le.h[1];
}

TEST(Dyngen, CompactFormIsTheThesissMultipleAngleForm) {
  const Dynamics d = derive(table(kTwoLink), Method::NewtonEuler);
  // Equal to the entry it came from, and written with cos(q2), no products.
  const CompactForm f = compact(d.M(0, 0), 2);
  EXPECT_TRUE(equal(to_ex(f), d.M(0, 0), 2));
  const std::string text = format(f, Style::Clyde);
  EXPECT_NE(text.find("cos(q2)"), std::string::npos) << text;
  EXPECT_EQ(text.find("c2"), std::string::npos) << text;
}

// A chain with every entry a symbol: n revolute joints alternating twist
// pi/2 and 0, then (prismatic) ones, general centres and diagonal inertias.
std::string symbolic_table(int n, bool with_prismatic) {
  std::ostringstream t;
  t << "gravity 0 0 -g\n";
  for (int i = 1; i <= n; ++i) {
    const std::string k = std::to_string(i);
    const bool p = with_prismatic && i == n;
    t << (p ? "P " : "R ") << "a" << k << ' ' << (i % 2 ? "pi/2" : "0") << ' ' << (p ? "0" : "d" + k)
      << " 0 m" << k << " cx" << k << " cy" << k << " 0 Ix" << k << " Iy" << k << " Iz" << k
      << " friction=b" << k << '\n';
  }
  return t.str();
}

TEST(Dyngen, NewtonEulerEqualsLagrangeEulerSymbolicallyUpToFourLinks) {
  for (int n = 1; n <= 4; ++n) {
    const SymChain ch = table(symbolic_table(n, n >= 3));
    const Dynamics ne = derive(ch, Method::NewtonEuler), le = derive(ch, Method::LagrangeEuler);
    for (int i = 0; i < n * n; ++i)
      EXPECT_TRUE(equal(ne.m[static_cast<std::size_t>(i)], le.m[static_cast<std::size_t>(i)], n))
          << "n = " << n << ", M entry " << i;
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(equal(ne.q[static_cast<std::size_t>(i)], le.q[static_cast<std::size_t>(i)], n))
          << "n = " << n << ", Q(" << i + 1 << ")";
  }
}

// The monomial rewrite of multiple_angles.hpp against the Laurent
// polynomial of the whole entry, on every entry of a four-link chain.
TEST(Dyngen, CompactFormEqualsItsEntryUpToFourLinks) {
  const int n = 4;
  const SymChain ch = table(symbolic_table(n, true));
  const Dynamics d = derive(ch, Method::NewtonEuler);
  for (std::size_t i = 0; i < d.m.size(); ++i)
    EXPECT_TRUE(equal(to_ex(compact(d.m[i], n)), d.m[i], n)) << "M entry " << i;
  for (std::size_t i = 0; i < d.q.size(); ++i)
    EXPECT_TRUE(equal(to_ex(compact(d.q[i], n)), d.q[i], n)) << "Q(" << i + 1 << ")";
}

TEST(Dyngen, CoefficientsFactorIntoParametersTimesRates) {
  std::map<std::string, GiNaC::symbol> s;
  const ex p = parse_expression("l3^2*m3+4*I3Y-4*I3X", s);
  const ex qd1 = joint(1).qd, qd2 = joint(2).qd, qd3 = joint(3).qd;
  const ex e = (-2 * p * (qd2 + qd3) * qd1).expand();
  const ex f = factor_coefficient(e, 3);
  EXPECT_TRUE((f - e).expand().is_zero()) << f;
  // A product of the number, qd1 and two sums: nothing expanded.
  ASSERT_TRUE(GiNaC::is_a<GiNaC::mul>(f)) << f;
  int sums = 0;
  for (std::size_t i = 0; i < f.nops(); ++i) sums += GiNaC::is_a<GiNaC::add>(f.op(i));
  EXPECT_EQ(sums, 2) << f;
  // Two classes of rate monomials: P (qd1 qd2 + qd1 qd3) + m3 qd3^2.
  const ex g = (e + s.at("m3") * qd3 * qd3).expand();
  const ex fg = factor_coefficient(g, 3);
  EXPECT_TRUE((fg - g).expand().is_zero()) << fg;
  EXPECT_TRUE(GiNaC::is_a<GiNaC::add>(fg) && fg.nops() == 2) << fg;
}

TEST(Dyngen, TableErrorsNameLineAndColumn) {
  const auto first_error = [](const std::string& text) {
    const SymTable t = parse_sym_table(text, "arm.dh");
    return t.errors.empty() ? std::string() : t.errors[0];
  };
  EXPECT_EQ(first_error("R l1 0 0 0 m1 0 0 0 0 0 (\n"),
            "arm.dh:1:26: error: expected a number or a name, found the end of '(' (in 'Izz')");
  EXPECT_EQ(first_error("R q1 0 0 0 m 0 0 0 0 0 0\n"),
            "arm.dh:1:3: error: 'q1' is a joint variable or the time; name the parameter otherwise "
            "(in 'a')");
  EXPECT_EQ(first_error("R l 0 0 0 m 0 0 0 0 0 0\nspeed 3\n"),
            "arm.dh:2:1: error: unknown line 'speed'; a line starts with R, P, gravity, end_point, "
            "end_mass or value");
  EXPECT_EQ(first_error("R l 0 0 0 m 0 0 0 0 0 0\nvalue k 2\n"),
            "arm.dh:2:1: error: value given for 'k', which no entry of the table uses");
  EXPECT_EQ(first_error("R l 0 0 0 -1 0 0 0 0 0 0\n"),
            "arm.dh:1:11: error: link 1: the mass is negative; a mass cannot be negative");
  EXPECT_EQ(first_error("R l 0 0 0 m 0 0 0 0 0 0 tan(l)\n").substr(0, 12), "arm.dh:1:25:");
  EXPECT_EQ(first_error("\" nothing\n"),
            "arm.dh:1:1: error: the table has no joint lines (a joint line starts with R or P)");
}

// --- against the arm block's numerics ---------------------------------------

// A double as the exact binary rational it is.
ex exact(double x) {
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mant = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mant) * GiNaC::pow(GiNaC::numeric(2), e - 53);
}

// Twists and offsets whose sines and cosines GiNaC knows exactly, so that
// the two chains are the same arm.
ex exact_angle(double x) {
  for (int k = -12; k <= 12; ++k)
    if (std::abs(x - k * std::numbers::pi / 6) < 1e-15) return k * GiNaC::Pi / 6;
  ADD_FAILURE() << "angle " << x << " is not a multiple of pi/6";
  return 0;
}

SymChain to_symbolic(const Chain& c) {
  SymChain s;
  for (const Link& l : c.links) {
    SymLink k;
    k.prismatic = l.joint == Link::Joint::Prismatic;
    k.a = exact(l.a);
    k.alpha = exact_angle(l.alpha);
    k.d = exact(l.d);
    k.theta = exact_angle(l.theta);
    k.mass = exact(l.mass);
    for (int i = 0; i < 3; ++i) {
      k.com[static_cast<std::size_t>(i)] = exact(l.com[i]);
      for (int j = 0; j < 3; ++j)
        k.inertia[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = exact(l.inertia(i, j));
    }
    k.friction = exact(l.friction);
    k.damper = exact(l.damper);
    k.spring = exact(l.spring);
    k.rest = exact(l.rest);
    s.links.push_back(k);
  }
  for (int i = 0; i < 3; ++i) {
    s.gravity[static_cast<std::size_t>(i)] = exact(c.gravity[i]);
    s.end_point[static_cast<std::size_t>(i)] = exact(c.end_point[i]);
  }
  s.end_mass = exact(c.end_mass);
  return s;
}

Chain random_arm(int n, std::mt19937_64& rng) {
  test::RandomChainOptions o;
  o.friction = true;
  o.springs = true;
  Chain c = test::random_chain(n, rng, o);
  std::uniform_int_distribution<int> pick(-6, 6);
  for (Link& l : c.links) {
    l.alpha = pick(rng) * std::numbers::pi / 6;
    l.theta = pick(rng) * std::numbers::pi / 6;
  }
  return c;
}

double at(const ex& e, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int n) {
  GiNaC::exmap m;
  for (int i = 0; i < n; ++i) {
    m[joint(i + 1).q] = exact(q[i]);
    m[joint(i + 1).qd] = exact(qd[i]);
    m[joint(i + 1).c] = exact(std::cos(q[i]));
    m[joint(i + 1).s] = exact(std::sin(q[i]));
  }
  return to_double(e.subs(m));
}

// The entries of d against the arm block's CRBA and RNEA on `chain`, at
// three random states, to 1e-12 of the largest entry.
void expect_matches_rnea(const Chain& chain, const Dynamics& d, std::mt19937_64& rng) {
  const int n = chain.joints();
  Workspace ws(chain);
  for (int trial = 0; trial < 3; ++trial) {
    const test::RandomState st = test::random_state(chain, rng);
    Eigen::MatrixXd m(n, n);
    Eigen::VectorXd q(n);
    mass_matrix(chain, ws, st.q, m);
    bias(chain, ws, st.q, st.qd, q);
    const double scale_m = m.cwiseAbs().maxCoeff(), scale_q = std::max(1.0, q.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        EXPECT_NEAR(at(d.M(i, j), st.q, st.qd, n), m(i, j), 1e-12 * scale_m)
            << "n = " << n << " M(" << i + 1 << "," << j + 1 << ")";
      EXPECT_NEAR(at(d.q[static_cast<std::size_t>(i)], st.q, st.qd, n), q[i], 1e-12 * scale_q)
          << "n = " << n << " Q(" << i + 1 << ")";
    }
  }
}

void expect_matches_rnea(int n, Method method, std::mt19937_64& rng) {
  const Chain chain = random_arm(n, rng);
  expect_matches_rnea(chain, derive(to_symbolic(chain), method), rng);
}

TEST(Dyngen, NewtonEulerMatchesRneaAndCrbaUpToSixLinksWithPrismaticJoints) {
  std::mt19937_64 rng(12);
  for (int n = 1; n <= 6; ++n) expect_matches_rnea(n, Method::NewtonEuler, rng);
}

TEST(Dyngen, LagrangeEulerMatchesRneaAndCrbaUpToSixLinks) {
  std::mt19937_64 rng(21);
  for (int n = 1; n <= 6; ++n) expect_matches_rnea(n, Method::LagrangeEuler, rng);
}

// The numeric chain of a table without symbols, not checked as the arm
// block's reader checks it (its inertias need not be a rigid body's).
Chain to_numeric(const SymChain& s) {
  Chain c;
  for (const SymLink& k : s.links) {
    Link l;
    l.joint = k.prismatic ? Link::Joint::Prismatic : Link::Joint::Revolute;
    l.a = to_double(k.a);
    l.alpha = to_double(k.alpha);
    l.d = to_double(k.d);
    l.theta = to_double(k.theta);
    l.mass = to_double(k.mass);
    for (int i = 0; i < 3; ++i) {
      l.com[i] = to_double(k.com[static_cast<std::size_t>(i)]);
      for (int j = 0; j < 3; ++j)
        l.inertia(i, j) = to_double(k.inertia[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
    }
    l.friction = to_double(k.friction);
    l.damper = to_double(k.damper);
    l.spring = to_double(k.spring);
    l.rest = to_double(k.rest);
    c.links.push_back(l);
  }
  for (int i = 0; i < 3; ++i) {
    c.gravity[i] = to_double(s.gravity[static_cast<std::size_t>(i)]);
    c.end_point[i] = to_double(s.end_point[static_cast<std::size_t>(i)]);
  }
  c.end_mass = to_double(s.end_mass);
  return c;
}

// The PUMA 560 (Corke's data, tests/blocks/arms/puma560.dh): exact
// decimals in the derivation (0.4318 is 4318/10000), doubles in the RNEA.
// The arm block's reader refuses the table: link 3's published principal
// moments 0.066, 0.086, 0.0125 break the triangle inequality (no rigid
// body has them); the RNEA computes with them all the same.
TEST(Dyngen, Puma560MatchesRneaAndCrba) {
  const SymTable t = read_sym_table(std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/puma560.dh");
  ASSERT_TRUE(t.ok()) << t.errors[0];
  const Chain chain = to_numeric(t.chain);
  ASSERT_EQ(chain.joints(), 6);
  std::mt19937_64 rng(560);
  for (Method method : {Method::NewtonEuler, Method::LagrangeEuler})
    expect_matches_rnea(chain, derive(t.chain, method), rng);
}

// --- the generated C++ (dyngen FILE cpp FILE.cpp, written at build time by
// tests/CMakeLists.txt) -------------------------------------------------------

}  // namespace
}  // namespace clyde::blocks::arm::symbolic

namespace clyde_dyngen {
void three_link(const double* q, const double* qd, double* m, double* Q);
void puma560(const double* q, const double* qd, double* m, double* Q);
void slide3(const double* q, const double* qd, double* m, double* Q);
}  // namespace clyde_dyngen

namespace clyde::blocks::arm::symbolic {
namespace {

using Generated = void (*)(const double*, const double*, double*, double*);

void expect_generated_matches_rnea(const std::string& arm, Generated f) {
  const SymTable t = read_sym_table(std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/" + arm + ".dh");
  ASSERT_TRUE(t.ok()) << t.errors[0];
  const Chain chain = to_numeric(t.chain);
  const int n = chain.joints();
  Workspace ws(chain);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const test::RandomState st = test::random_state(chain, rng);
    Eigen::MatrixXd m(n, n);
    Eigen::VectorXd q(n);
    mass_matrix(chain, ws, st.q, m);
    bias(chain, ws, st.q, st.qd, q);
    std::vector<double> gm(static_cast<std::size_t>(n * n)), gq(static_cast<std::size_t>(n));
    f(st.q.data(), st.qd.data(), gm.data(), gq.data());
    const double scale_m = m.cwiseAbs().maxCoeff(), scale_q = std::max(1.0, q.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        EXPECT_NEAR(gm[static_cast<std::size_t>(i * n + j)], m(i, j), 1e-12 * scale_m)
            << arm << " M(" << i + 1 << "," << j + 1 << ")";
      EXPECT_NEAR(gq[static_cast<std::size_t>(i)], q[i], 1e-12 * scale_q) << arm << " Q(" << i + 1 << ")";
    }
  }
}

TEST(Dyngen, GeneratedCppMatchesRneaAndCrba) {
  expect_generated_matches_rnea("three_link", &clyde_dyngen::three_link);
  expect_generated_matches_rnea("puma560", &clyde_dyngen::puma560);
  expect_generated_matches_rnea("slide3", &clyde_dyngen::slide3);
}

}  // namespace
}  // namespace clyde::blocks::arm::symbolic
