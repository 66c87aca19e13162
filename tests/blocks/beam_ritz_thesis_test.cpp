// beam_ritz against the thesis's printed n = 6 expressions (appendix 3,
// "the expansion form of B, H, an C of section 4.4"), transcribed below as
// printed. The thesis's coordinates are beta_k (y = sum beta_k x^k), ours
// q_k = beta_k L^k; its M is the beam's mass rho L, without hub inertia or
// tip mass; its gravity acts along +X0 (theta = 0 hanging), ours along -Y0,
// so its Q1 is our theta + pi/2. Its B is eq. 4-36's D; its H has only the
// hub's row, the centrifugal terms being in C.
//
// What agrees: B (all of it) and the hub's row of H z' + C. What does not:
// in rows 2..6 of C the printed elastic and centrifugal terms have the sign
// opposite to ours (and to the printed gravity term's). With eq. 4-36 as
// printed, D q'' + H q' + C = tau, that is a negative stiffness (-K q): the
// straight beam would be unstable. Ours conserve energy (beam_ritz_test.cpp);
// the REDUCE listing's line C(J,1) := M*DTH**2*... - EI*... has the same
// sign as the printed result, so the listing, not the typesetting, has it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "blocks/beam/ritz_model.hpp"

namespace clyde::blocks {
namespace {

struct Printed {
  Eigen::MatrixXd b;  // B(J,K), J, K = 1..6
  Eigen::VectorXd h;  // the row H(1, .) times the velocities (the others are 0)
  Eigen::VectorXd c;  // C(J,1)
};

// The printed expressions at Q = (Q1, Q2..Q6), DTH = theta', velocities dq.
Printed printed(double M, double L, double G, double EI, const Eigen::VectorXd& Q,
                const Eigen::VectorXd& dq) {
  auto P = [&](int e) { return std::pow(L, e); };
  const double Q2 = Q(1), Q3 = Q(2), Q4 = Q(3), Q5 = Q(4), Q6 = Q(5), DTH = dq(0);
  Printed p{Eigen::MatrixXd(6, 6), Eigen::VectorXd::Zero(6), Eigen::VectorXd(6)};
  for (int j = 1; j <= 6; ++j)
    for (int k = 1; k <= 6; ++k) p.b(j - 1, k - 1) = M * P(j + k) / (j + k + 1);  // the printed table
  p.b(0, 0) = P(2) * M *
              (13860 * P(10) * Q6 * Q6 + 30030 * P(9) * Q6 * Q5 + 32760 * P(8) * Q6 * Q4 +
               16380 * P(8) * Q5 * Q5 + 36036 * P(7) * Q6 * Q3 + 36036 * P(7) * Q5 * Q4 +
               40040 * P(6) * Q6 * Q2 + 40040 * P(6) * Q5 * Q3 + 20020 * P(6) * Q4 * Q4 +
               45045 * P(5) * Q5 * Q2 + 45045 * P(5) * Q4 * Q3 + 51480 * P(4) * Q4 * Q2 +
               25740 * P(4) * Q3 * Q3 + 60060 * P(3) * Q3 * Q2 + 36036 * P(2) * Q2 * Q2 + 60060) /
              180180;
  // H(1,J), J = 2..6: L^(J+2) M DTH (a Q6 L^4 + b Q5 L^3 + c Q4 L^2 + d Q3 L + e Q2) / den.
  const double h[5][6] = {{280, 315, 360, 420, 504, 1260},
                          {252, 280, 315, 360, 420, 1260},
                          {2520, 2772, 3080, 3465, 3960, 13860},
                          {330, 360, 396, 440, 495, 1980},
                          {1980, 2145, 2340, 2574, 2860, 12870}};
  for (int j = 2; j <= 6; ++j) {
    const double* r = h[j - 2];
    const double hj = P(j + 2) * M * DTH *
                      (r[0] * P(4) * Q6 + r[1] * P(3) * Q5 + r[2] * P(2) * Q4 + r[3] * L * Q3 + r[4] * Q2) / r[5];
    p.h(0) += hj * dq(j - 1);
  }
  const double s = std::sin(Q(0)), co = std::cos(Q(0));
  p.c(0) = G * L * M *
           (60 * co * P(5) * Q6 + 70 * co * P(4) * Q5 + 84 * co * P(3) * Q4 + 105 * co * P(2) * Q3 +
            140 * co * L * Q2 + 210 * s) / 420;
  // C(J,1), J = 2..6: L^(J-1) (g sin(Q1) G L M + centrifugal M DTH^2 Q_K L^(K+1)
  //                            - elastic EI Q_K L^(K-2)) / den, K = 6..2.
  const double c[5][12] = {
      {840, 280, 315, 360, 420, 504, 30240, 25200, 20160, 15120, 10080, 2520},
      {630, 252, 280, 315, 360, 420, 75600, 60480, 45360, 30240, 15120, 2520},
      {5544, 2520, 2772, 3080, 3465, 3960, 1425600, 1108800, 798336, 498960, 221760, 27720},
      {4620, 2310, 2520, 2772, 3080, 3465, 2079000, 1584000, 1108800, 665280, 277200, 27720},
      {25740, 13860, 15015, 16380, 18018, 20020, 18018000, 13513500, 9266400, 5405400, 2162160, 180180}};
  for (int j = 2; j <= 6; ++j) {
    const double* r = c[j - 2];
    double sum = r[0] * s * G * L * M;
    for (int k = 6; k >= 2; --k) {
      const int at = 6 - k;
      sum += r[1 + at] * P(k + 1) * M * DTH * DTH * Q(k - 1) - r[6 + at] * P(k - 2) * EI * Q(k - 1);
    }
    p.c(j - 1) = P(j - 1) * sum / r[11];
  }
  return p;
}

TEST(BeamRitzThesis, TheSixthOrderExpressionsOfAppendix3) {
  const beam::RitzBeam beam{.EI = 3.5, .rho = 1.7, .L = 0.8, .I0 = 0, .m = 0, .g = 9.81};
  const beam::RitzModel model(6, beam);
  // beta = T^-1 q: T = diag(1, L^2, ..., L^6).
  Eigen::VectorXd t(6);
  t(0) = 1;
  for (int k = 2; k <= 6; ++k) t(k - 1) = std::pow(beam.L, k);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd z(6), zd(6);
    for (int i = 0; i < 6; ++i) z(i) = u(rng), zd(i) = 4 * u(rng);
    const Eigen::VectorXd beta = z.cwiseQuotient(t), dbeta = zd.cwiseQuotient(t);
    Eigen::VectorXd thesis_q = beta;
    thesis_q(0) = z(0) + std::numbers::pi / 2;
    const Printed p = printed(beam.rho * beam.L, beam.L, beam.g, beam.EI, thesis_q, dbeta);

    // In beta: D_beta = T D T, and the forces scale by T.
    const Eigen::MatrixXd d = t.asDiagonal() * model.mass_matrix(z) * t.asDiagonal();
    EXPECT_LT((d - p.b).cwiseAbs().maxCoeff(), 1e-13 * p.b.cwiseAbs().maxCoeff()) << "B = D";

    const Eigen::VectorXd ours = t.cwiseProduct(model.velocity_terms(z, zd) + model.static_terms(z));
    const Eigen::VectorXd theirs = p.h + p.c;
    EXPECT_NEAR(theirs(0), ours(0), 1e-12 * (1 + std::abs(ours(0)))) << "the hub's row";
    // Rows 2..6: our gravity part (the terms at q = 0, z' = 0) agrees; the
    // rest, elastic and centrifugal, has the opposite sign.
    Eigen::VectorXd hub_only = Eigen::VectorXd::Zero(6);
    hub_only(0) = z(0);
    const Eigen::VectorXd gravity = t.cwiseProduct(model.static_terms(hub_only));
    for (int j = 1; j < 6; ++j) {
      const double flipped = gravity(j) - (ours(j) - gravity(j));
      EXPECT_NEAR(theirs(j), flipped, 1e-12 * (1 + std::abs(flipped))) << "row " << j + 1;
      EXPECT_GT(std::abs(theirs(j) - ours(j)), 1e-6 * std::abs(ours(j))) << "row " << j + 1;
    }
  }
}

}  // namespace
}  // namespace clyde::blocks
