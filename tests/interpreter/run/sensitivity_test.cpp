// Forward sensitivities by CVODES with the tapes' AD as the sensitivity
// equations' right-hand side (run/sensitivity_run.hpp): x' = -a x against
// its closed form, a parameter acting through a derived constant (an
// INITIAL statement), a mass-spring-damper's position and an output's
// sensitivities against central differences of accurate simulations, and
// the structural check that sends models with events to differences.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/run/sensitivity_check.hpp"
#include "interpreter/run/sensitivity_run.hpp"
#include "interpreter/run/simulator.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class Sensitivity : public SessionTest {
 protected:
  const interp::Model& model() { return *session().model(); }
  int variable(const std::string& name) {
    const std::vector<int> v = model().resolve_name(name);
    EXPECT_EQ(v.size(), 1u) << name;
    return v.empty() ? -1 : v.front();
  }
  static interp::SolverSettings accurate(interp::Method method = interp::Method::Bdf, double rtol = 1e-10) {
    interp::SolverSettings s;
    s.method = method;
    s.rtol = rtol;
    s.atol = rtol * 1e-2;
    return s;
  }
  static std::vector<double> grid(double t1, int n) {
    std::vector<double> t;
    for (int k = 0; k <= n; ++k) t.push_back(t1 * k / n);
    return t;
  }
  // `variable` at `times` simulated with parameter `p` at `value`.
  std::vector<double> simulated(int p, double value, int variable, const std::vector<double>& times) {
    interp::Simulator sim(model(), accurate(interp::Method::Dopri45, 1e-13));
    interp::RunState st;
    interp::Overrides pars = session().parameters();
    pars[p] = value;
    interp::RunRequest req;
    req.t0 = times.front();
    req.t1 = times.back();
    req.dt = times[1] - times[0];
    const interp::Results r = sim.run(st, pars, session().initial_values(), req, {variable});
    EXPECT_FALSE(r.failure) << r.failure->message;
    std::vector<double> v;
    for (size_t k = 0; k < r.rows(); ++k) v.push_back(r.at(k, 0));
    return v;
  }
};

TEST_F(Sensitivity, DecayAgainstItsClosedForm) {
  write("dec.t", "CONTINUOUS SYSTEM dec\nSTATE x\nDER dx\ndx = -a*x\na: 0.7\nx: 1.5\nEND\n");
  ASSERT_TRUE(run("syst dec")) << err();
  const int a = variable("a"), x = variable("x");
  const std::vector<double> times = grid(3, 30);
  for (interp::Method method : {interp::Method::Bdf, interp::Method::Adams}) {
    const interp::OutputSensitivities os =
        interp::output_sensitivities(model(), accurate(method), {}, {}, {a}, {x}, 0, times);
    ASSERT_EQ(os.failure, "");
    EXPECT_TRUE(os.differenced_blocks.empty());
    double worst = 0;
    for (size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      const Eigen::Index r = static_cast<Eigen::Index>(k);
      EXPECT_NEAR(os.values(r, 0), 1.5 * std::exp(-0.7 * t), 1e-8);
      worst = std::max(worst, std::abs(os.d[0](r, 0) - (-t * 1.5 * std::exp(-0.7 * t))));
    }
    // |dx/da| peaks at 0.79 (t = 1/a): the error is the tolerance's.
    EXPECT_LT(worst, 1e-8) << interp::method_name(method);
  }
}

TEST_F(Sensitivity, ThroughADerivedConstant) {
  // rate is the per-run tape's: tau's derivative must pass through it.
  write("lag.t", "CONTINUOUS SYSTEM lag\nSTATE x\nDER dx\nINITIAL\nrate = 1/tau\nSORT\n"
                 "dx = -rate*x\ntau: 0.5\nx: 2\nEND\n");
  ASSERT_TRUE(run("syst lag")) << err();
  const int tau = variable("tau"), x = variable("x");
  const std::vector<double> times = grid(2, 20);
  const interp::OutputSensitivities os =
      interp::output_sensitivities(model(), accurate(), {}, {}, {tau}, {x}, 0, times);
  ASSERT_EQ(os.failure, "");
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    // x = 2 exp(-t/tau): dx/dtau = 2 t / tau^2 exp(-t/tau).
    EXPECT_NEAR(os.d[0](static_cast<Eigen::Index>(k), 0), 2 * t / 0.25 * std::exp(-t / 0.5), 1e-8) << t;
  }
}

TEST_F(Sensitivity, MassSpringDamperAndAnOutputAgainstDifferences) {
  write("msd.t", "CONTINUOUS SYSTEM msd\nSTATE x v\nDER dx dv\nOUTPUT y\ndx = v\n"
                 "dv = -(k*x + c*v)/m\ny = g*x*x\nm: 1.3\nk: 5\nc: 0.8\ng: 2\nx: 1\nEND\n");
  ASSERT_TRUE(run("syst msd")) << err();
  const std::vector<int> params = {variable("k"), variable("c"), variable("m"), variable("g")};
  const int x = variable("x"), y = variable("y");
  const std::vector<double> times = grid(4, 40);
  const interp::OutputSensitivities os =
      interp::output_sensitivities(model(), accurate(), {}, {}, params, {x, y}, 0, times);
  ASSERT_EQ(os.failure, "");
  ASSERT_EQ(os.d.size(), 2u);
  const double values[] = {5, 0.8, 1.3, 2};
  for (size_t j = 0; j < params.size(); ++j)
    for (int q = 0; q < 2; ++q) {
      const int v = q == 0 ? x : y;
      // The five-point stencil of simulations at rtol 1e-12: truncation
      // h^4 ~ 1e-12, the solver's noise 1e-12 / h ~ 1e-9 relative.
      const double h = 1e-3 * values[j];
      std::vector<std::vector<double>> at;
      for (double step : {-2.0, -1.0, 1.0, 2.0}) at.push_back(simulated(params[j], values[j] + step * h, v, times));
      double worst = 0, scale = 0;
      for (size_t k = 0; k < times.size(); ++k) {
        const double fd = (at[0][k] - 8 * at[1][k] + 8 * at[2][k] - at[3][k]) / (12 * h);
        scale = std::max(scale, std::abs(fd));
        worst = std::max(worst, std::abs(os.d[static_cast<size_t>(q)](static_cast<Eigen::Index>(k),
                                                                       static_cast<Eigen::Index>(j)) - fd));
      }
      if (j == 3 && q == 0) {
        // g does not move x: its sensitivity is exactly 0.
        EXPECT_EQ(os.d[0].col(3).cwiseAbs().maxCoeff(), 0);
        EXPECT_LT(worst, 1e-9);
        continue;
      }
      EXPECT_GT(scale, 0.05) << j << " " << q;
      // The sensitivities' own error at rtol 1e-10.
      EXPECT_LT(worst, 1e-8 * scale) << "parameter " << j << ", variable " << q;
      if (std::getenv("SENS_SHOW")) std::printf("parameter %zu variable %d: %.3g relative\n", j, q, worst / scale);
    }
  // y = g x^2: dy/dg = x^2 exactly at every point, from the output tape.
  for (size_t k = 0; k < times.size(); ++k) {
    const Eigen::Index r = static_cast<Eigen::Index>(k);
    EXPECT_NEAR(os.d[1](r, 3), os.values(r, 0) * os.values(r, 0), 1e-14);
  }
}

TEST_F(Sensitivity, ThroughANativeBlockDifferencedByItsUnits) {
  // A parsed PD-controlled three-link arm whose M^-1 and Q come from the
  // mq3 block (the thesis's MQValue as native code); the block has no
  // Jacobian of its own, so its units are differenced.
  std::string tl = "CONTINUOUS SYSTEM tl\nINPUT MM11 MM12 MM13 MM21 MM22 MM23 MM31 MM32 MM33 Q1 Q2 Q3\n"
                   "STATE theta1 theta2 theta3 thetadot1 thetadot2 thetadot3\n"
                   "DER dtheta1 dtheta2 dtheta3 dthetadot1 dthetadot2 dthetadot3\n"
                   "u1 = kp*(0.3 - theta1) - kd*thetadot1\nu2 = kp*(0.5 - theta2) - kd*thetadot2\n"
                   "u3 = kp*(0.2 - theta3) - kd*thetadot3\n";
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    tl += "dtheta" + k + " = thetadot" + k + "\ndthetadot" + k + " = MM" + k + "1*(u1 - Q1) + MM" + k +
          "2*(u2 - Q2) + MM" + k + "3*(u3 - Q3)\n";
  }
  write("tl.t", tl + "kp: 20\nkd: 4\nEND\n");
  std::string loop = "CONNECTING SYSTEM loop\n";
  for (const char* v : {"theta1", "theta2", "theta3", "thetadot1", "thetadot2", "thetadot3"})
    loop += std::string(v) + "[m] = " + v + "[tl]\n";
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    loop += "Q" + k + "[tl] = Q" + k + "[m]\n";
    for (int j = 1; j <= 3; ++j) loop += "MM" + k + std::to_string(j) + "[tl] = MM" + k + std::to_string(j) + "[m]\n";
  }
  write("loop.t", loop + "END\n");
  blocks::register_all();
  ASSERT_TRUE(run("syst tl m=mq3 loop")) << err();
  const std::vector<int> params = {variable("kp"), variable("kd")};
  ASSERT_FALSE(interp::sensitivity_obstacle(model(), params));
  const int q2 = variable("theta2");
  const std::vector<double> times = grid(1, 10);
  const interp::OutputSensitivities os =
      interp::output_sensitivities(model(), accurate(), {}, {}, params, {q2}, 0, times);
  ASSERT_EQ(os.failure, "");
  ASSERT_EQ(os.differenced_blocks.size(), 1u);
  EXPECT_EQ(interp::differenced_text(model(), os.differenced_blocks), "central differences of the units of block m");
  const double values[] = {20, 4};
  for (size_t j = 0; j < 2; ++j) {
    const double h = 1e-3 * values[j];
    std::vector<std::vector<double>> at;
    for (double step : {-2.0, -1.0, 1.0, 2.0}) at.push_back(simulated(params[j], values[j] + step * h, q2, times));
    double worst = 0, scale = 0;
    for (size_t k = 0; k < times.size(); ++k) {
      const double fd = (at[0][k] - 8 * at[1][k] + 8 * at[2][k] - at[3][k]) / (12 * h);
      scale = std::max(scale, std::abs(fd));
      worst = std::max(worst, std::abs(os.d[0](static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) - fd));
    }
    EXPECT_GT(scale, 1e-3) << j;
    EXPECT_LT(worst, 1e-8 * scale) << j;
    if (std::getenv("SENS_SHOW")) std::printf("mq3, parameter %zu: %.3g relative\n", j, worst / scale);
  }
}

TEST_F(Sensitivity, AFailedRunSaysWhereItStopped) {
  // x' = a x^2 from 1 at a = 1 blows up at t = 1.
  write("blow.t", "CONTINUOUS SYSTEM blow\nSTATE x\nDER dx\ndx = a*x*x\na: 1\nx: 1\nEND\n");
  ASSERT_TRUE(run("syst blow")) << err();
  const interp::OutputSensitivities os =
      interp::output_sensitivities(model(), accurate(), {}, {}, {variable("a")}, {variable("x")}, 0, grid(2, 20));
  EXPECT_EQ(os.failure.rfind("CVODES stopped at t = 0.99", 0), 0u) << os.failure;
  if (std::getenv("SENS_SHOW")) std::printf("%s\n", os.failure.c_str());
}

TEST_F(Sensitivity, ModelsWithEventsAreRefused) {
  write("osc.t", "CONTINUOUS SYSTEM osc\nSTATE x v\nDER dx dv\ndx = v\ndv = -k*x - c*v\nk: 4\nc: 0.5\nx: 1\nEND\n");
  write("cnt.t", "DISCRETE SYSTEM cnt\nSTATE n\nNEW nn\nTIME t\nTSAMP ts\nnn = n + 1\nts = t + 0.1\nEND\n");
  write("sw.t", "CONTINUOUS SYSTEM sw\nSTATE x\nDER dx\ndx = IF x < 1 THEN k ELSE -k\nk: 1\nEND\n");
  write("ball.t", "CONTINUOUS SYSTEM ball\nSTATE h v\nDER dh dv\ndh = v\ndv = -g\n"
                  "WHEN h < 0 THEN v = -0.8*v\ng: 9.81\nh: 1\nEND\n");
  ASSERT_TRUE(run("syst osc")) << err();
  EXPECT_FALSE(interp::sensitivity_obstacle(model(), {variable("k")}));
  ASSERT_TRUE(run("syst osc cnt")) << err();
  auto why = interp::sensitivity_obstacle(model(), {variable("k")});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("DISCRETE SYSTEM cnt samples"), std::string::npos) << *why;
  ASSERT_TRUE(run("syst sw")) << err();
  why = interp::sensitivity_obstacle(model(), {variable("k")});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("x < 1"), std::string::npos) << *why;
  EXPECT_NE(why->find("switches"), std::string::npos) << *why;
  ASSERT_TRUE(run("syst ball")) << err();
  why = interp::sensitivity_obstacle(model(), {variable("g")});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("resets states"), std::string::npos) << *why;
}

}  // namespace
}  // namespace clyde::test
