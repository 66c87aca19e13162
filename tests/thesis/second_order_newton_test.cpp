// CVODE's Newton systems through the half-size Schur complement on the
// thesis's mechanical models: the rows it eliminates are found in the
// models' Jacobians (the spring beam's angles, the three-link arm's joint
// angles, whose derivatives are their velocities; none in a first-order
// system), and a whole BDF run gives what the whole LU gives.
#include <cstdlib>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/solvers/second_order_lu.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class SecondOrderNewton : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  }
  const interp::Model& model() { return *session().model(); }
  std::string state_name(int i) {
    const interp::Model& m = model();
    for (const interp::ModelVariable& v : m.variables())
      if (v.slot == m.state_slots()[static_cast<size_t>(i)]) return v.name;
    return "?";
  }
  std::string derivative_name(int i) {
    const interp::Model& m = model();
    for (const interp::ModelVariable& v : m.variables())
      if (v.slot == m.derivative_slots()[static_cast<size_t>(i)]) return v.name;
    return "?";
  }
  // df/dy at the initial state, by the model's own Jacobian.
  Eigen::MatrixXd jacobian() {
    interp::RunState st;
    EXPECT_EQ(interp::prepare_run(model(), st, session().parameters(), session().initial_values(), 0), "");
    interp::ModelOde ode(model(), st);
    const int n = static_cast<int>(model().state_slots().size());
    std::vector<double> y;
    for (uint32_t s : model().state_slots()) y.push_back(st.slots[s]);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    EXPECT_EQ(ode.jacobian(0, y.data(), {J.data(), 0, n, -1, -1}), 0);
    return J;
  }
  struct Solved {
    std::vector<double> y;
    interp::SolverStats stats;
  };
  // CVODE BDF at 1e-9 from the initial state to t1.
  Solved solve(double t1, bool second_order) {
    interp::RunState st;
    EXPECT_EQ(interp::prepare_run(model(), st, session().parameters(), session().initial_values(), 0), "");
    interp::ModelOde ode(model(), st);
    interp::SolverSettings s;
    s.method = interp::Method::Bdf;
    s.rtol = s.atol = 1e-9;
    s.second_order_newton = second_order;
    std::vector<double> y;
    for (uint32_t slot : model().state_slots()) y.push_back(st.slots[slot]);
    auto integ = interp::Integrator::create(s, ode, static_cast<int>(y.size()), 0);
    integ->start(0, y.data());
    double t = 0;
    EXPECT_NE(integ->advance(t1, t1, t, y.data()), interp::StepStatus::Failed) << integ->failure();
    return {y, integ->stats()};
  }
};

TEST_F(SecondOrderNewton, FindsTheSpringBeamsAnglesAndVelocities) {
  ASSERT_TRUE(run("syst springbeam(4)\npar eta: 1e-4\npar g: 9.81")) << err();
  const Eigen::MatrixXd J = jacobian();
  const interp::SecondOrderRows rows = interp::find_second_order_rows(J);
  // The joint angles q1..q4, each with its velocity qd1..qd4.
  ASSERT_EQ(rows.rows.size(), 4u);
  for (size_t k = 0; k < rows.rows.size(); ++k) {
    const std::string q = state_name(rows.rows[k]), v = state_name(rows.partners[k]);
    EXPECT_EQ(derivative_name(rows.rows[k]), "d" + q);
    EXPECT_EQ(v, "qd" + q.substr(1)) << "the velocity of " << q;
    // The block's unit is differenced: one, to the difference's rounding.
    EXPECT_NEAR(J(rows.rows[k], rows.partners[k]), 1, 1e-6);
  }
}

TEST_F(SecondOrderNewton, FindsTheThreeLinkArmsJointAngles) {
  ASSERT_TRUE(run("thesis_arm 0.5\ninit theta2: 0.3")) << err();
  const interp::SecondOrderRows rows = interp::find_second_order_rows(jacobian());
  ASSERT_EQ(rows.rows.size(), 3u);
  for (size_t k = 0; k < 3; ++k)
    EXPECT_EQ(state_name(rows.partners[k]), "thetadot" + state_name(rows.rows[k]).substr(5))
        << state_name(rows.rows[k]);
}

TEST_F(SecondOrderNewton, FindsNothingInAFirstOrderSystem) {
  write("twotank.t",
        "CONTINUOUS SYSTEM twotank\nSTATE h1 h2\nDER dh1 dh2\n"
        "dh1 = 0.5 - 0.8*sqrt(h1) + 0.1*h2\ndh2 = 0.8*sqrt(h1) - 0.6*sqrt(h2)\n"
        "h1: 1\nh2: 0.5\nEND\n");
  ASSERT_TRUE(run("syst twotank")) << err();
  EXPECT_TRUE(interp::find_second_order_rows(jacobian()).empty());
  const Solved s = solve(2, true);
  EXPECT_EQ(s.stats.jacobian, "automatic differentiation of the tapes, dense");
}

TEST_F(SecondOrderNewton, ASpringBeamRunGivesWhatTheWholeLuGives) {
  ASSERT_TRUE(run("syst springbeam(8)\npar eta: 1e-4\npar g: 9.81")) << err();
  const Solved schur = solve(0.2, true), whole = solve(0.2, false);
  ASSERT_EQ(schur.y.size(), 16u);
  // The same Newton corrections up to rounding, which the step sequences
  // then amplify: the same solution well inside the global error of a
  // tolerance 1e-9 over 0.2 s (some 1e-8 here), and step counts a few per
  // cent apart (over 0.1 to 0.4 s: 0 to 4 % with the block's exact
  // Jacobian, 0 to 6 % with its differenced one; 2.6 % here).
  for (size_t i = 0; i < schur.y.size(); ++i) EXPECT_NEAR(schur.y[i], whole.y[i], 1e-6) << i;
  EXPECT_NEAR(static_cast<double>(schur.stats.steps), static_cast<double>(whole.stats.steps),
              0.05 * static_cast<double>(whole.stats.steps));
  EXPECT_NE(schur.stats.jacobian.find(", dense, LU of the 8-state Schur complement (8 eliminated)"),
            std::string::npos)
      << schur.stats.jacobian;
  EXPECT_EQ(whole.stats.jacobian.find("Schur"), std::string::npos) << whole.stats.jacobian;
}

TEST_F(SecondOrderNewton, AThreeLinkArmRunGivesWhatTheWholeLuGives) {
  ASSERT_TRUE(run("thesis_arm 0.5\ninit theta2: 0.3")) << err();
  const Solved schur = solve(2, true), whole = solve(2, false);
  for (size_t i = 0; i < schur.y.size(); ++i) EXPECT_NEAR(schur.y[i], whole.y[i], 1e-7) << i;
  EXPECT_NE(schur.stats.jacobian.find("LU of the 3-state Schur complement (3 eliminated)"),
            std::string::npos)
      << schur.stats.jacobian;
}

}  // namespace
}  // namespace clyde::test
