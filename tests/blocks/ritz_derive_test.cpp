// The symbolic Ritz-Kantorovitch link (blocks/arm/symbolic/ritz_derive.hpp,
// thesis section 4.4): its two forms of Lagrange's equations agree; the
// n = 6 result against appendix 3's printed D (B), H and C, parsed as
// printed, term by term; and D, H, C against the numeric beam_ritz block
// (blocks/beam/ritz_model.hpp) at random states for n = 2..8.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "blocks/arm/symbolic/ritz_derive.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "blocks/beam/ritz_model.hpp"

namespace clyde::blocks::arm::symbolic {
namespace {

using GiNaC::ex;

bool zero(const ex& e) { return e.expand().is_zero(); }

// d/dt along q' of an expression in cos theta, sin theta (c1, s1) and q2..qn.
ex ddt(const ex& e, int n) {
  ex out = (-joint(1).s * e.diff(joint(1).c) + joint(1).c * e.diff(joint(1).s)) * joint(1).qd;
  for (int k = 2; k <= n; ++k) out += e.diff(joint(k).q) * joint(k).qd;
  return out;
}

TEST(RitzDerive, TheTwoFormsOfLagrangesEquationsAgree) {
  // Eq. 2-20's H (d2K/dq'dq) with C = -d(K - P)/dq, and the Christoffel H
  // with C = dP/dq, give the same H q' + C; D is symmetric, dD/dt - 2 H
  // skew for the Christoffel form.
  for (int n : {2, 3, 5}) {
    const RitzDynamics r = derive_ritz(n, RitzGravity::AlongMinusY0);
    for (int i = 0; i < n; ++i) {
      ex thesis = r.c[static_cast<std::size_t>(i)], christoffel = r.c_potential[static_cast<std::size_t>(i)];
      for (int j = 0; j < n; ++j) {
        thesis += r.H(i, j) * joint(j + 1).qd;
        christoffel += r.Hc(i, j) * joint(j + 1).qd;
        EXPECT_TRUE(zero(r.D(i, j) - r.D(j, i))) << n << ": D(" << i + 1 << "," << j + 1 << ")";
        const ex s_ij = ddt(r.D(i, j), n) - 2 * r.Hc(i, j);
        const ex s_ji = ddt(r.D(j, i), n) - 2 * r.Hc(j, i);
        EXPECT_TRUE(zero(s_ij + s_ji)) << n << ": dD/dt - 2H not skew at " << i + 1 << "," << j + 1;
      }
      EXPECT_TRUE(zero(thesis - christoffel)) << n << ": row " << i + 1;
    }
  }
}

// Appendix 3 as printed (thesis text, the OCR's LaTeX markup taken off:
// Q_6 -> Q6, \cos -> COS, ^{**2} -> **2; nothing else changed). REDUCE's
// names: M the beam's mass (rho L), G gravity along +X0, DTH = theta'.
const char* const kAppendix3 = R"(
B(1,1) = (L**2*M*(13860*L**10*Q6**2+30030*L**9*Q6*Q5+32760*L**8*Q6*Q4+16380*L**8*Q5**2+36036*L**7*Q6*Q3+36036*L**7*Q5*Q4+40040*L**6*Q6*Q2+40040*L**6*Q5*Q3+20020*L**6*Q4**2+45045*L**5*Q5*Q2+45045*L**5*Q4*Q3+51480*L**4*Q4*Q2+25740*L**4*Q3**2+60060*L**3*Q3*Q2+36036*L**2*Q2**2+60060))/180180
B(1,2) = L**3*M/4
B(1,3) = L**4*M/5
B(1,4) = L**5*M/6
B(1,5) = L**6*M/7
B(1,6) = L**7*M/8
B(2,1) = L**3*M/4
B(2,2) = L**4*M/5
B(2,3) = L**5*M/6
B(2,4) = L**6*M/7
B(2,5) = L**7*M/8
B(2,6) = L**8*M/9
B(3,1) = L**4*M/5
B(3,2) = L**5*M/6
B(3,3) = L**6*M/7
B(3,4) = L**7*M/8
B(3,5) = L**8*M/9
B(3,6) = L**9*M/10
B(4,1) = L**5*M/6
B(4,2) = L**6*M/7
B(4,3) = L**7*M/8
B(4,4) = L**8*M/9
B(4,5) = L**9*M/10
B(4,6) = L**10*M/11
B(5,1) = L**6*M/7
B(5,2) = L**7*M/8
B(5,3) = L**8*M/9
B(5,4) = L**9*M/10
B(5,5) = L**10*M/11
B(5,6) = L**11*M/12
B(6,1) = L**7*M/8
B(6,2) = L**8*M/9
B(6,3) = L**9*M/10
B(6,4) = L**10*M/11
B(6,5) = L**11*M/12
B(6,6) = L**12*M/13
H(1,1) = 0
H(1,2) = (L**4*M*DTH*(280*L**4*Q6+315*L**3*Q5+360*L**2*Q4+420*L*Q3+504*Q2))/1260
H(1,3) = (L**5*M*DTH*(252*L**4*Q6+280*L**3*Q5+315*L**2*Q4+360*L*Q3+420*Q2))/1260
H(1,4) = (L**6*M*DTH*(2520*L**4*Q6+2772*L**3*Q5+3080*L**2*Q4+3465*L*Q3+3960*Q2))/13860
H(1,5) = (L**7*M*DTH*(330*L**4*Q6+360*L**3*Q5+396*L**2*Q4+440*L*Q3+495*Q2))/1980
H(1,6) = (L**8*M*DTH*(1980*L**4*Q6+2145*L**3*Q5+2340*L**2*Q4+2574*L*Q3+2860*Q2))/12870
C(1,1) = (G*L*M*(60*COS(Q1)*L**5*Q6+70*COS(Q1)*L**4*Q5+84*COS(Q1)*L**3*Q4+105*COS(Q1)*L**2*Q3+140*COS(Q1)*L*Q2+210*SIN(Q1)))/420
C(2,1) = (L*(840*SIN(Q1)*G*L*M+280*L**7*M*DTH**2*Q6+315*L**6*M*DTH**2*Q5+360*L**5*M*DTH**2*Q4+420*L**4*M*DTH**2*Q3-30240*L**4*EI*Q6+504*L**3*M*DTH**2*Q2-25200*L**3*EI*Q5-20160*L**2*EI*Q4-15120*L*EI*Q3-10080*EI*Q2))/2520
C(3,1) = (L**2*(630*SIN(Q1)*G*L*M+252*L**7*M*DTH**2*Q6+280*L**6*M*DTH**2*Q5+315*L**5*M*DTH**2*Q4+360*L**4*M*DTH**2*Q3-75600*L**4*EI*Q6+420*L**3*M*DTH**2*Q2-60480*L**3*EI*Q5-45360*L**2*EI*Q4-30240*L*EI*Q3-15120*EI*Q2))/2520
C(4,1) = (L**3*(5544*SIN(Q1)*G*L*M+2520*L**7*M*DTH**2*Q6+2772*L**6*M*DTH**2*Q5+3080*L**5*M*DTH**2*Q4+3465*L**4*M*DTH**2*Q3-1425600*L**4*EI*Q6+3960*L**3*M*DTH**2*Q2-1108800*L**3*EI*Q5-798336*L**2*EI*Q4-498960*L*EI*Q3-221760*EI*Q2))/27720
C(5,1) = (L**4*(4620*SIN(Q1)*G*L*M+2310*L**7*M*DTH**2*Q6+2520*L**6*M*DTH**2*Q5+2772*L**5*M*DTH**2*Q4+3080*L**4*M*DTH**2*Q3-2079000*L**4*EI*Q6+3465*L**3*M*DTH**2*Q2-1584000*L**3*EI*Q5-1108800*L**2*EI*Q4-665280*L*EI*Q3-277200*EI*Q2))/27720
C(6,1) = (L**5*(25740*SIN(Q1)*G*L*M+13860*L**7*M*DTH**2*Q6+15015*L**6*M*DTH**2*Q5+16380*L**5*M*DTH**2*Q4+18018*L**4*M*DTH**2*Q3-18018000*L**4*EI*Q6+20020*L**3*M*DTH**2*Q2-13513500*L**3*EI*Q5-9266400*L**2*EI*Q4-5405400*L*EI*Q3-2162160*EI*Q2))/180180
)";

// The printed entries by name ("B(1,1)"), parsed by GiNaC in our symbols:
// Q1 = theta, Qk = q_k, DTH = qd1, G = g, EI; M a symbol of its own.
struct Appendix3 {
  GiNaC::symbol M{"M"};
  std::map<std::string, ex> entries;
};

Appendix3 parse_appendix3() {
  Appendix3 a;
  const RitzSymbols& s = ritz_symbols();
  GiNaC::symtab table{{"M", a.M}, {"L", s.L}, {"G", s.g}, {"EI", s.EI}, {"DTH", joint(1).qd}};
  for (int k = 1; k <= 6; ++k) table["Q" + std::to_string(k)] = joint(k).q;
  GiNaC::parser reader(table, true);  // strict: an unknown name is an error
  std::istringstream lines(kAppendix3);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    const std::size_t eq = line.find(" = ");
    std::string rhs = line.substr(eq + 3);
    for (std::size_t at; (at = rhs.find("**")) != std::string::npos;) rhs.replace(at, 2, "^");
    for (const char* f : {"SIN", "COS"})
      for (std::size_t at; (at = rhs.find(f)) != std::string::npos;)
        rhs.replace(at, 3, std::string(f) == "SIN" ? "sin" : "cos");
    a.entries[line.substr(0, eq)] = reader(rhs);
  }
  return a;
}

// Ours in the printed one's terms: no hub inertia, no tip mass, rho = M/L,
// cos theta and sin theta as cos(Q1), sin(Q1).
ex as_printed(const ex& e, const Appendix3& a) {
  const RitzSymbols& s = ritz_symbols();
  const GiNaC::lst to{s.I0 == 0, s.m == 0, s.rho == a.M / s.L, joint(1).c == GiNaC::cos(joint(1).q),
                      joint(1).s == GiNaC::sin(joint(1).q)};
  return e.subs(to).expand();
}

TEST(RitzDerive, AppendixThreeTermByTerm) {
  const Appendix3 a = parse_appendix3();
  ASSERT_EQ(a.entries.size(), 36u + 6u + 6u);
  const RitzDynamics r = derive_ritz(6, RitzGravity::AlongX0);
  auto name = [](char m, int i, int j) {
    return std::string(1, m) + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
  };
  // B (eq. 4-36's D): every entry exactly.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_TRUE(zero(a.entries.at(name('B', i + 1, j + 1)) - as_printed(r.D(i, j), a))) << name('B', i + 1, j + 1);
  // H: the hub's row as printed; rows 2..6 are printed as zeros, and so are
  // ours in eq. 2-20's form (the beam's d2K/dq'dq vanishes).
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const ex printed = i == 0 ? a.entries.at(name('H', 1, j + 1)) : ex(0);
      EXPECT_TRUE(zero(printed - as_printed(r.H(i, j), a))) << name('H', i + 1, j + 1);
    }
  // C: the hub's row agrees exactly; in rows 2..6 the printed centrifugal
  // (DTH^2) and elastic (EI) terms have the opposite sign, gravity's the
  // same: printed = 2 (ours with DTH = EI = 0) - ours, exactly, and not
  // ours. The REDUCE listing's line C(J,1) := M*DTH**2*... - EI*... has that
  // sign: it adds dL/dq where eq. 2-21 subtracts it, so the listing, not the
  // printing, is wrong; with it eq. 4-36 has the stiffness -K (the straight
  // beam unstable) and a centrifugal softening.
  const GiNaC::lst still{joint(1).qd == 0, ritz_symbols().EI == 0};
  EXPECT_TRUE(zero(a.entries.at("C(1,1)") - as_printed(r.c[0], a)));
  for (int i = 1; i < 6; ++i) {
    const ex ours = as_printed(r.c[static_cast<std::size_t>(i)], a);
    const ex printed = a.entries.at(name('C', i + 1, 1));
    EXPECT_FALSE(zero(printed - ours)) << "C(" << i + 1 << ",1)";
    EXPECT_TRUE(zero(printed - (2 * ours.subs(still) - ours))) << "C(" << i + 1 << ",1)";
  }
}

// --- against beam_ritz: its q_k = beta_k L^k, gravity along -Y0.

TEST(RitzDerive, SameDHCAsTheBeamRitzBlock) {
  const beam::RitzBeam beam{.EI = 3.5, .rho = 1.7, .L = 0.8, .I0 = 0.3, .m = 0.45, .g = 9.81};
  const RitzSymbols& s = ritz_symbols();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 2; n <= 8; ++n) {
    const RitzDynamics r = derive_ritz(n, RitzGravity::AlongMinusY0);
    const beam::RitzModel model(n, beam);
    Eigen::VectorXd t(n);  // z = T beta
    for (int k = 0; k < n; ++k) t(k) = k == 0 ? 1 : std::pow(beam.L, k + 1);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd z(n), zd(n);
      for (int i = 0; i < n; ++i) z(i) = (i ? 0.3 : 3) * u(rng), zd(i) = 4 * u(rng);
      GiNaC::lst at{s.I0 == beam.I0, s.m == beam.m, s.rho == beam.rho, s.L == beam.L,
                    s.EI == beam.EI, s.g == beam.g, joint(1).c == std::cos(z(0)),
                    joint(1).s == std::sin(z(0))};
      for (int k = 0; k < n; ++k) {
        at.append(joint(k + 1).q == z(k) / t(k));
        at.append(joint(k + 1).qd == zd(k) / t(k));
      }
      auto value = [&](const ex& e) { return to_double(e.subs(at)); };
      // In beta the block's matrices are T D T, T H T and T C.
      const Eigen::MatrixXd d = t.asDiagonal() * model.mass_matrix(z) * t.asDiagonal();
      const Eigen::MatrixXd h = t.asDiagonal() * model.coriolis_matrix(z, zd) * t.asDiagonal();
      const Eigen::VectorXd c = t.cwiseProduct(model.static_terms(z));
      const Eigen::VectorXd all = t.cwiseProduct(model.velocity_terms(z, zd) + model.static_terms(z));
      const double scale = 1 + d.cwiseAbs().maxCoeff() + h.cwiseAbs().maxCoeff() + all.cwiseAbs().maxCoeff();
      for (int i = 0; i < n; ++i) {
        double thesis_row = value(r.c[static_cast<std::size_t>(i)]);
        for (int j = 0; j < n; ++j) {
          EXPECT_NEAR(value(r.D(i, j)), d(i, j), 1e-12 * scale) << n << ": D" << i + 1 << j + 1;
          EXPECT_NEAR(value(r.Hc(i, j)), h(i, j), 1e-12 * scale) << n << ": H" << i + 1 << j + 1;
          thesis_row += value(r.H(i, j)) * zd(j) / t(j);
        }
        EXPECT_NEAR(value(r.c_potential[static_cast<std::size_t>(i)]), c(i), 1e-12 * scale) << n << ": C" << i + 1;
        EXPECT_NEAR(thesis_row, all(i), 1e-12 * scale) << n << ": (H q' + C)" << i + 1;
      }
    }
  }
}

TEST(RitzDerive, RejectsOrdersOutsideTwoToTwelve) {
  EXPECT_THROW(derive_ritz(1), std::invalid_argument);
  EXPECT_THROW(derive_ritz(13), std::invalid_argument);
}

}  // namespace
}  // namespace clyde::blocks::arm::symbolic
