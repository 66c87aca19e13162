// A native block's unit without a Jacobian of its own is differenced inside
// the dual tape: the three-link arm's gravity stiffness dQ/dtheta at rest
// (the mq3 block, by the arm dynamics) against the Newton-Euler torque of
// the thesis's equations differentiated by a five-point stencil.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "blocks/registry.hpp"
#include "interpreter/run/jacobian.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/session/session.hpp"
#include "tests/support/three_link.hpp"

namespace clyde::test {
namespace {

TEST(BlockJacobian, TheArmsGravityStiffnessMatchesNewtonEuler) {
  blocks::register_all();
  std::ostringstream out, err;
  interp::Session s(out, err);
  // The angles from a connecting system's parameters, the velocities 0.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("clyde-block-jacobian-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Vec3 q(0.3, -0.7, 0.4);
  {
    std::ofstream f(dir / "atrest.t");
    f << "CONNECTING SYSTEM atrest\n";
    for (int i = 1; i <= 3; ++i)
      f << "theta" << i << "[MQValue] = a" << i << "\nthetadot" << i << "[MQValue] = 0\n";
    f << "a1: 0.3\na2: -0.7\na3: 0.4\nEND\n";
  }
  ASSERT_TRUE(s.run_line("syst MQValue=mq3 " + (dir / "atrest.t").string(), "test", 1)) << err.str();
  std::filesystem::remove_all(dir);
  const interp::Model& m = *s.model();
  interp::RunState st;
  ASSERT_EQ(interp::prepare_run(m, st, s.parameters(), s.initial_values(), 0), "");
  interp::run(m.rhs(), st.slots.data(), st.modes.data());
  interp::run(m.rest(), st.slots.data(), st.modes.data());
  auto slot = [&](std::string name) {
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::vector<int> v = m.resolve_name(name);
    EXPECT_EQ(v.size(), 1u) << name;
    return v.empty() ? 0u : m.variables()[static_cast<size_t>(v.front())].slot;
  };
  const std::vector<uint32_t> cols = {slot("a1"), slot("a2"), slot("a3")};
  const std::vector<uint32_t> rows = {slot("Q1"), slot("Q2"), slot("Q3")};
  interp::JacobianMethod how;
  const Eigen::MatrixXd J = interp::model_jacobian(m, st, cols, rows, &how);

  const ThreeLinkParams p = thesis_listing();
  const Eigen::Matrix3d expected = gravity_stiffness(p, q);
  // Central differences with cbrt(eps) steps: about eps^(2/3) relative.
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-7 * expected.cwiseAbs().maxCoeff())
      << J << "\n\n" << expected;
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1.0) << "gravity stiffness is not negligible";
  ASSERT_EQ(how.differenced.size(), 1u);
  EXPECT_EQ(how.differenced[0], "block MQValue");
  EXPECT_EQ(how.description(),
            "automatic differentiation of the tapes; central differences for block MQValue");

  // A block parameter's column: central differences of the run's start.
  const std::vector<uint32_t> g = {slot("G")};
  const Eigen::MatrixXd dG = interp::model_jacobian(m, st, g, rows, &how);
  const Vec3 per_g = newton_euler_Q(p, q, Vec3::Zero()) / p.G;  // Q is linear in G at rest
  EXPECT_LT((dG.col(0) - per_g).cwiseAbs().maxCoeff(), 1e-7) << dG.transpose();
  EXPECT_EQ(how.differenced.back(), "parameter G");
}

}  // namespace
}  // namespace clyde::test
