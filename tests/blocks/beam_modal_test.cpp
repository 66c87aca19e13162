// Section 4.3's modal model: its cantilever modes are eq. 4-23's (the
// thesis's own normalisation constant B1 is 1), and its frequencies and
// transfer function converge to the exact model's as modes are added.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Dense>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "blocks/beam/cantilever_modes.hpp"
#include "blocks/beam/exact_analysis.hpp"

namespace clyde::blocks::beam {
namespace {

using C = std::complex<double>;

TEST(CantileverModes, AreNormalisedAsEq4_23) {
  using boost::math::quadrature::gauss_kronrod;
  for (const CantileverMode& mode : cantilever_modes(12)) {
    const double square = gauss_kronrod<double, 61>::integrate(
        [&](double xi) { return mode.shape(xi) * mode.shape(xi); }, 0, 1, 15, 1e-14);
    const double moment = gauss_kronrod<double, 61>::integrate(
        [&](double xi) { return xi * mode.shape(xi); }, 0, 1, 15, 1e-14);
    EXPECT_NEAR(square, 1, 1e-12) << "x = " << mode.x;
    EXPECT_NEAR(moment, mode.first_moment(), 1e-12) << "x = " << mode.x;
    EXPECT_NEAR(std::abs(mode.shape(1)), 2, 1e-9) << "the free end's |Phi| is 2";
    // The thesis's B1 = sqrt(ans2/ans1) (appendix 3, ValueB1B2B3B4) is 1.
    const double l = mode.x;
    if (l > 20) continue;  // its cosh(2 lambda L) terms cancel beyond that
    double ans1 = 2 * std::sinh(l) * std::sinh(2 * l) * std::sin(l) -
                  2 * std::sinh(l) * std::cosh(2 * l) * std::cos(l) + 10 * std::sinh(l) * std::cos(l) +
                  8 * std::sinh(l) * std::sin(l) * l;
    ans1 += 2 * std::sinh(2 * l) * std::cosh(l) * std::cos(l) + 3 * std::sinh(2 * l) * std::cos(2 * l);
    ans1 += 3 * std::sinh(2 * l) - 2 * std::cosh(l) * std::cosh(2 * l) * std::sin(l) -
            10 * std::cosh(l) * std::sin(l) - 3 * std::cosh(2 * l) * std::sin(2 * l) +
            2 * std::cosh(2 * l) * l - 2 * std::cos(2 * l) * l - 3 * std::sin(2 * l);
    const double ans2 = 2 * l * (4 * std::sinh(l) * std::sin(l) + std::cosh(2 * l) - std::cos(2 * l));
    EXPECT_NEAR(std::sqrt(ans2 / ans1), 1, 1e-6) << "x = " << l;
  }
}

// The modal model's flexible frequencies: its generalised eigenvalues.
std::vector<double> modal_frequencies(const BeamParameters& p, int n) {
  const ModalModel mm = modal_model(p, n);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(mm.stiffness, mm.mass);
  std::vector<double> w;
  for (int i = 1; i <= n; ++i) w.push_back(std::sqrt(es.eigenvalues()(i)));
  return w;
}

C modal_tip_angle(const BeamParameters& p, int n, C s) {
  const ModalModel mm = modal_model(p, n);
  const Eigen::MatrixXcd Z = s * s * mm.mass.cast<C>() + mm.stiffness.cast<C>();
  return (mm.outputs.row(2).cast<C>() * Z.partialPivLu().solve(mm.input.cast<C>()))(0);
}

TEST(BeamModal, ConvergesToTheExactModel) {
  // Observed: the first frequency's error falls as N^-7 and G(50 j)'s as
  // N^-6 without a tip mass (G(50j): 6.8e-7, 1.1e-8, 1.8e-10 at N = 8, 16,
  // 32); with one, whose shear the cantilever modes cannot represent at the
  // free end, as N^-3 (3.5e-4, 4.4e-5, 5.5e-6).
  struct Case {
    BeamParameters p;
    double order;  // of G's error in N
  };
  const Case cases[] = {{BeamParameters{}, 6}, {BeamParameters{.I0 = 0.5}, 6}, {BeamParameters{.m = 0.5}, 3}};
  for (const Case& c : cases) {
    const double exact1 = flexible_frequencies(c.p, 1)[0];
    const C s(0, 50), exact = exact_response(c.p, s).tip_angle;
    double previous_w = 0, previous_g = 0;
    for (int n : {4, 8, 16}) {
      const double error_w = modal_frequencies(c.p, n)[0] / exact1 - 1;
      const double error_g = std::abs(modal_tip_angle(c.p, n, s) / exact - 1.0);
      // Rayleigh-Ritz: from above, to the eigensolver's 1e-11 (K spans omega^2).
      EXPECT_GT(error_w, -1e-10);
      if (previous_g > 0) {
        const double rate = std::log2(previous_g / error_g);
        EXPECT_NEAR(rate, c.order, 0.5) << "N = " << n;
        if (previous_w > 1e-9) {
          EXPECT_LT(error_w, previous_w);
        }
      }
      previous_w = error_w;
      previous_g = error_g;
    }
  }
}

TEST(BeamModal, HasTheRigidBody) {
  const BeamParameters p{.I0 = 0.2, .m = 0.1};
  const C s(1e-5, 1e-5);
  EXPECT_NEAR(std::abs(modal_tip_angle(p, 6, s) * p.total_inertia() * s * s), 1, 1e-6);
}

}  // namespace
}  // namespace clyde::blocks::beam
