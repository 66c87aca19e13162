// The native blocks' own Jacobians (Block::jacobian) against a five-point
// difference of their evaluate() at random states, and the checker's own
// sensitivity: a wrong entry of the size a dropped term leaves is caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <utility>
#include <string>
#include <vector>

#include "blocks/arm_block.hpp"
#include "blocks/beam/beam_exact_block.hpp"
#include "blocks/beam/beam_modal_block.hpp"
#include "blocks/beam/beam_ritz.hpp"
#include "blocks/beam/beam_springs.hpp"
#include "blocks/spring_beam.hpp"
#include "blocks/beam/ritz_model.hpp"
#include "tests/blocks/support/block_bench.hpp"
#include "tests/blocks/support/jacobian_check.hpp"
#include "blocks/registry.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::blocks {
namespace {

// The stencil decides agreement to about 1e-10 of a row's scale; the exact
// Jacobians are rounding apart from it.
constexpr double kAgree = 1e-8;

std::unique_ptr<interp::Block> ritz(int n) {
  std::string error;
  std::unique_ptr<interp::Block> b = BeamRitzBlock::make({std::to_string(n)}, error);
  EXPECT_TRUE(b) << error;
  return b;
}

// Every state a random value of its scale (angles and deflections `pos`,
// rates `vel`), the input tau random too.
void randomise(test::BlockBench& bench, std::mt19937& rng, double pos, double vel) {
  std::uniform_real_distribution<double> u(-1, 1);
  const auto& vars = bench.block().variables();
  for (size_t v = 0; v < vars.size(); ++v) {
    // A rate's name is its coordinate's with d: thetad, qd2, phid1.
    std::string stem = vars[v].name;
    while (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem.back()))) stem.pop_back();
    const bool rate = !stem.empty() && stem.back() == 'd';
    if (vars[v].kind == interp::BlockVarKind::State) bench.slots()[v] = (rate ? vel : pos) * u(rng);
    if (vars[v].kind == interp::BlockVarKind::Input) bench.slots()[v] = 3 * u(rng);
  }
}

TEST(ExactJacobian, BeamRitzAgreesWithTheStencilAtRandomStates) {
  std::mt19937 rng(11);
  // Small orders: D's condition number (66, 1.1e3, 1.2e5) times the
  // stencil's rounding stays below the tolerance; the higher orders are
  // checked in the equations' own terms below.
  for (int n : {2, 3, 4}) {
    test::BlockBench bench(ritz(n));
    // Every term present: hub inertia, tip mass, gravity.
    bench.at("I0") = 0.2;
    bench.at("m") = 0.1;
    bench.at("g") = 9.81;
    ASSERT_EQ(bench.start(), "");
    double worst = 0;
    for (int trial = 0; trial < 4; ++trial) {
      randomise(bench, rng, 0.05, 3);
      bench.at("theta") = 2 * trial - 3;  // large hub angles: gravity's sin and cos
      const test::JacobianComparison c = test::compare_jacobian(bench);
      worst = std::max(worst, c.worst);
      EXPECT_TRUE(c.own) << "n = " << n;
      EXPECT_LT(c.worst, kAgree) << "n = " << n << " trial " << trial << "\nexact\n"
                                 << c.exact << "\nstencil\n" << c.stencil;
    }
    std::printf("  beam_ritz(%d)     worst row error against the stencil %.1e\n", n, worst);
  }
}

// The chains: beam_springs on its hub, springbeam clamped (both over
// blocks/beam/spring_chain), and the arm block's thesis arm and a table with
// a prismatic joint and twists, with every joint term and gravity.
TEST(ExactJacobian, ChainsAndLinearBeamsAgreeWithTheStencilAtRandomStates) {
  std::mt19937 rng(17);
  std::string error;
  struct Case {
    std::string name;
    std::unique_ptr<interp::Block> block;
    std::vector<std::pair<std::string, double>> set;
    double pos, vel;
  };
  std::vector<Case> cases;
  cases.push_back({"beam_springs(6)", BeamSpringsBlock::make({"6"}, error),
                   {{"eta", 1e-3}, {"m", 0.1}, {"g", 9.81}}, 0.3, 3});
  cases.push_back({"beam_springs(1)", BeamSpringsBlock::make({"1"}, error), {{"g", 9.81}}, 0.3, 3});
  cases.push_back({"springbeam(5)", SpringBeamBlock::make({"5"}, error), {{"eta", 1e-4}}, 0.3, 3});
  cases.push_back({"arm", ArmBlock::make({}, error),
                   {{"b1", 0.3}, {"k2", 5}, {"r2", 0.2}, {"c3", 0.1}, {"me", 0.5}}, 1.5, 2});
  const std::string table = std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/slide3.dh";
  cases.push_back({"arm slide3", ArmBlock::make({table}, error), {{"me", 0.2}}, 0.8, 1});
  // The linear beams: [A B] and C of their realisations.
  cases.push_back({"beam_modal(4)", beam::BeamModalBlock::make({"4"}, error), {{"m", 0.1}, {"I0", 0.2}}, 0.3, 3});
  cases.push_back({"beam_exact(5)", beam::BeamExactBlock::make({"5"}, error), {{"m", 0.1}, {"a", 0.5}}, 0.3, 3});
  for (Case& c : cases) {
    ASSERT_TRUE(c.block) << c.name << ": " << error;
    test::BlockBench bench(std::move(c.block));
    for (const auto& [name, value] : c.set) bench.at(name) = value;
    ASSERT_EQ(bench.start(), "") << c.name;
    double worst = 0;
    for (int trial = 0; trial < 3; ++trial) {
      randomise(bench, rng, c.pos, c.vel);
      const test::JacobianComparison r = test::compare_jacobian(bench);
      worst = std::max(worst, r.worst);
      EXPECT_TRUE(r.own) << c.name;
      EXPECT_LT(r.worst, kAgree) << c.name << " trial " << trial << "\nexact\n"
                                 << r.exact << "\nstencil\n" << r.stencil;
    }
    std::printf("  %-16s worst row error against the stencil %.1e\n", c.name.c_str(), worst);
  }
}

// At n = 10 cond D is 2.4e14: differences of z'' itself are rounding, so J is
// checked as what it solves. Differentiating D(z) z'' = rhs(z, z', tau)
// gives D J = d/dx [rhs(x) - D(z) a] at a = z'' held, and that function is
// smooth and well conditioned: a stencil of it through the model's other,
// separately written terms (mass_matrix, velocity_terms, static_terms)
// is exact to ~1e-12. D J is compared to it row by row relative to
// (|D| |J|)'s row, the size of the rounding any solve with D leaves.
TEST(ExactJacobian, RitzJacobianSolvesTheDifferentiatedEquations) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {2, 6, 8, 10}) {
    beam::RitzModel model(n, {.EI = 50, .rho = 1, .L = 1, .I0 = 0.2, .m = 0.1, .g = 9.81});
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd z(n), zd(n), zdd(n);
      for (int i = 0; i < n; ++i) {
        z(i) = 0.05 * u(rng);
        zd(i) = 3 * u(rng);
      }
      z(0) = 2 * trial - 2;
      const double tau = 3 * u(rng);
      Eigen::MatrixXd J(n, 2 * n + 1);
      model.acceleration_jacobian(z, zd, tau, zdd, J);
      Eigen::VectorXd check(n);
      model.accelerations(z, zd, tau, check);
      EXPECT_EQ(zdd, check) << "one code path for the values";
      const Eigen::VectorXd held = zdd;
      auto g = [&](Eigen::VectorXd x) {
        const Eigen::VectorXd zz = x.head(n), vv = x.segment(n, n);
        Eigen::VectorXd r = -model.velocity_terms(zz, vv) - model.static_terms(zz);
        r(0) += x(2 * n);
        return Eigen::VectorXd(r - model.mass_matrix(zz) * held);
      };
      Eigen::VectorXd x(2 * n + 1);
      x << z, zd, tau;
      Eigen::MatrixXd S(n, 2 * n + 1);
      for (int c = 0; c <= 2 * n; ++c) {
        const double h = 1e-3 * std::max(std::fabs(x(c)), 1.0);
        auto at = [&](double by) {
          Eigen::VectorXd y = x;
          y(c) += by * h;
          return g(y);
        };
        S.col(c) = (at(-2) - 8 * at(-1) + 8 * at(1) - at(2)) / (12 * h);
      }
      const Eigen::MatrixXd D = model.mass_matrix(z);
      const Eigen::MatrixXd DJ = D * J, scale = D.cwiseAbs() * J.cwiseAbs();
      for (int r = 0; r < n; ++r) {
        const double err = (DJ.row(r) - S.row(r)).cwiseAbs().maxCoeff();
        const double size = std::max(scale.row(r).maxCoeff(), S.row(r).cwiseAbs().maxCoeff());
        EXPECT_LT(err, kAgree * size) << "n = " << n << " trial " << trial << " row " << r
                                      << "\nD J\n" << DJ << "\nstencil\n" << S;
      }
    }
  }
}

TEST(ExactJacobian, TheCheckerCatchesAWrongEntry) {
  std::mt19937 rng(3);
  test::BlockBench bench(ritz(3));
  bench.at("g") = 9.81;
  ASSERT_EQ(bench.start(), "");
  randomise(bench, rng, 0.05, 3);
  const test::JacobianComparison c = test::compare_jacobian(bench);
  ASSERT_LT(c.worst, kAgree);
  // A term dropped from one entry (here: that entry off by 1e-6 of its
  // row's scale, smaller than any term of the model at these states).
  Eigen::MatrixXd wrong = c.exact;
  const Eigen::Index row = wrong.rows() - 1;
  Eigen::Index col = 0;
  const double scale = c.stencil.row(row).cwiseAbs().maxCoeff(&col);
  wrong(row, col) += 1e-6 * scale;
  EXPECT_GT(test::worst_row_error(wrong, c.stencil), kAgree);
}

// linearize takes the block's own Jacobian (nothing differenced), and the
// undamped beam's poles are on the imaginary axis to rounding: real parts
// below 1e-12 of the magnitude (1e-9 with the differenced Jacobian and the
// unbalanced eigenvalue solver), the frequencies those of the generalised
// symmetric problem det(K - w^2 D) = 0 that omega1 is the first of.
class RitzPoles : public clyde::test::SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    register_all();
  }
};

TEST_F(RitzPoles, AreUndampedAndTheBlockIsNotDifferenced) {
  ASSERT_TRUE(run("syst beam_ritz(6)\nlinearize\nsimu 0 1e-6 1e-6\n")) << err();
  ASSERT_TRUE(run("disp linear\n")) << err();
  EXPECT_NE(out().find("at t = 0, by automatic differentiation of the tapes\nA\n"), std::string::npos)
      << out();
  // `poles` prints "0", then "re" or "re ± im j" a line, by magnitude.
  ASSERT_TRUE(run("poles\n")) << err();
  std::istringstream lines(out());
  std::string line;
  std::vector<std::pair<double, double>> p;  // (re, im)
  while (std::getline(lines, line)) {
    const size_t pm = line.find(" \u00b1 ");
    p.emplace_back(std::stod(line), pm == std::string::npos ? 0.0 : std::stod(line.substr(pm + 4)));
  }
  ASSERT_EQ(p.size(), 7u) << out();  // the rigid mode's double 0, five pairs
  EXPECT_EQ(p[0].first, 0.0);
  EXPECT_LT(std::fabs(p[1].first), 1e-9);
  for (size_t k = 2; k < p.size(); ++k)
    EXPECT_LT(std::fabs(p[k].first), 1e-12 * p[k].second) << line;
  EXPECT_NEAR(p[2].second, final_value("omega1"), 1e-7 * final_value("omega1"));
  ASSERT_TRUE(run("algor bdf\nsimu 0 0.1\ndisp solver\n")) << err();
  EXPECT_NE(out().find("jacobians    1 (automatic differentiation of the tapes, dense"), std::string::npos)
      << out();
}

}  // namespace
}  // namespace clyde::blocks
