// LINEARIZE, DISP LINEAR, POLES, ZEROS, BODE, STEP and IMPULSE in a session:
// a parsed model's linearisation (by the model's Jacobian, so compared to
// 1e-7), the same system written as a tf or ss block giving the same Bode,
// responses kept as runs, and a block that knows its transfer function
// answering from it.
#include <cmath>
#include <complex>

#include "blocks/registry.hpp"
#include "interpreter/analysis/poles.hpp"
#include "interpreter/session/linear_analysis.hpp"
#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kMsd = R"(CONTINUOUS SYSTEM msd
" m x'' + c x' + k x = F
INPUT F
OUTPUT x
STATE x v
DER dx dv
dx = v
dv = (F - c*v - k*x)/m
F: 0
m: 1
c: 2
k: 5
END
)";

class AnalysisCommands : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    write("msd.t", kMsd);
  }
  const interp::LinearModel& linear() {
    EXPECT_TRUE(session().linear());
    return session().linear()->linear;
  }
  // Column `name` of the latest run.
  std::vector<double> column(const std::string& name) {
    const interp::Results& r = results();
    const int c = r.column_of(name);
    EXPECT_GE(c, 0) << name;
    std::vector<double> out;
    for (size_t i = 0; c >= 0 && i < r.rows(); ++i) out.push_back(r.value(i, c));
    return out;
  }
};

void expect_close(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double tol) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), tol * std::max(1.0, want.cwiseAbs().maxCoeff()))
      << got << "\nvs\n" << want;
}

TEST_F(AnalysisCommands, LinearizeGivesTheMatricesOfAParsedSystem) {
  ASSERT_TRUE(run("syst msd\nlinearize\ndisp linear")) << err();
  EXPECT_NE(out().find("2 states, inputs F (the unconnected inputs), outputs x (the OUTPUT variables)"),
            std::string::npos)
      << out();
  const interp::LinearModel& lm = linear();
  expect_close(lm.ss.A, (Eigen::MatrixXd(2, 2) << 0, 1, -5, -2).finished(), 1e-7);
  expect_close(lm.ss.B, (Eigen::MatrixXd(2, 1) << 0, 1).finished(), 1e-7);
  expect_close(lm.ss.C, (Eigen::MatrixXd(1, 2) << 1, 0).finished(), 1e-7);
  expect_close(lm.ss.D, Eigen::MatrixXd::Zero(1, 1), 1e-7);
  EXPECT_EQ(lm.states, (std::vector<std::string>{"x", "v"}));
  EXPECT_NE(out().find("A\n      x   v\n  x   0   1\n  v  -5  -2\n"), std::string::npos) << out();
}

TEST_F(AnalysisCommands, AParameterMayBeTheInput) {
  // d(dv)/dk = -x / m: -2 at x = 2.
  ASSERT_TRUE(run("syst msd\ninit x: 2\nlinearize k -> x v")) << err();
  expect_close(linear().ss.B, (Eigen::MatrixXd(2, 1) << 0, -2).finished(), 1e-7);
  expect_close(linear().ss.C, Eigen::MatrixXd::Identity(2, 2), 1e-7);
}

TEST_F(AnalysisCommands, CommandsLineariseAgainWhenASettingChanged) {
  ASSERT_TRUE(run("syst msd\npoles")) << err();
  EXPECT_EQ(out(), "linearize: 2 states, inputs F (the unconnected inputs), outputs x (the OUTPUT "
                   "variables)\n-1 ± 2 j\n");
  ASSERT_TRUE(run("poles")) << err();
  EXPECT_EQ(out(), "-1 ± 2 j\n") << "no new linearisation while nothing changed";
  ASSERT_TRUE(run("par k: 10\npoles")) << err();
  EXPECT_NE(out().find("linearize: "), std::string::npos);
  EXPECT_NE(out().find("-1 ± 3 j\n"), std::string::npos) << out();
}

TEST_F(AnalysisCommands, BodeOfTheParsedSystemEqualsItsTfAndSsBlocks) {
  ASSERT_TRUE(run("syst msd\nbode 0.1 100 60")) << err();
  const std::vector<double> mag = column("magnitude"), phase = column("phase"), re = column("real");
  ASSERT_EQ(mag.size(), 60u);
  for (const char* block : {"syst g=tf(1, 1 2 5)", "syst g=ss(0 1; -5 -2, 0; 1, 1 0)"}) {
    ASSERT_TRUE(run(std::string(block) + "\nbode 0.1 100 60")) << err();
    const std::vector<double> m2 = column("magnitude"), p2 = column("phase"), r2 = column("real");
    ASSERT_EQ(m2.size(), mag.size());
    for (size_t i = 0; i < mag.size(); ++i) {
      EXPECT_NEAR(m2[i], mag[i], 1e-7 * mag[i]) << block << " at " << i;
      EXPECT_NEAR(p2[i], phase[i], 1e-6) << block << " at " << i;
      EXPECT_NEAR(r2[i], re[i], 1e-7 * mag[i]) << block << " at " << i;
    }
  }
}

TEST_F(AnalysisCommands, ResponsesAreKeptAsRunsThatPlotAndExportSee) {
  ASSERT_TRUE(run("syst msd\nbode 0.1 100\nplot dB\nexport b.csv\nstep 5\nexport s.csv\ndisp runs")) << err();
  const std::string csv = read("b.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "omega,magnitude,dB,phase,real,imaginary");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 301);
  EXPECT_EQ(read("s.csv").substr(0, 4), "t,x\n");
  EXPECT_NE(out().find("run 1: msd, bode of x <- F, 300 frequencies from 0.1 to 100 rad/s\n"),
            std::string::npos)
      << out();
  EXPECT_NE(out().find("run 2: msd, step response of x <- F, 0 to 5, 1001 points  (latest)"),
            std::string::npos)
      << out();
  // The Bode run's panel: against omega, on a log axis.
  const interp::Figure f = session().plot().figure(session().runs());
  ASSERT_EQ(f.panels.size(), 1u);
  EXPECT_TRUE(f.panels[0].log_x);
  EXPECT_EQ(f.panels[0].xlabel, "omega");
  // The step's final value is the static gain 1/k.
  EXPECT_NEAR(column("x").back(), (1 - std::exp(-5.0) * (std::cos(10.0) + 0.5 * std::sin(10.0))) / 5, 1e-9);
}

TEST_F(AnalysisCommands, ErrorsNameTheArgument) {
  ASSERT_TRUE(run("syst msd"));
  EXPECT_FALSE(run("linearize q -> x"));
  EXPECT_NE(err().find("cmd:1:11: error: no variable named 'q'"), std::string::npos) << err();
  EXPECT_FALSE(run("linearize x -> x"));
  EXPECT_NE(err().find("cmd:1:11: error: 'x' is not a parameter or an input"), std::string::npos) << err();
  EXPECT_FALSE(run("linearize F x"));
  EXPECT_NE(err().find("expected '->'"), std::string::npos) << err();
  EXPECT_FALSE(run("bode 0 10"));
  EXPECT_NE(err().find("cmd:1:6: error: the lowest frequency must be above 0"), std::string::npos) << err();
  EXPECT_FALSE(run("linearize F -> x v\nzeros"));
  EXPECT_NE(err().find("cmd:2:1: error: zeros need a square channel"), std::string::npos) << err();
}

// A block that knows its transfer function, G(s) = 1 / (s^2 + 2 s + 5), in
// closed form, and counts how often it is asked; its own equations realise
// G too (observable form), so that it also simulates.
class KnownResponse final : public interp::AnalyticResponse {
 public:
  KnownResponse(int u, int y) : u_(u), y_(y) {}
  std::vector<int> inputs() const override { return {u_}; }
  std::vector<int> outputs() const override { return {y_}; }
  std::complex<double> response(int, int, std::complex<double> s) const override {
    ++asked;
    return 1.0 / (s * s + 2.0 * s + 5.0);
  }
  std::vector<std::complex<double>> poles(int count) const override {
    ++asked;
    std::vector<std::complex<double>> p = {{-1, 2}, {-1, -2}};
    p.resize(std::min<size_t>(p.size(), static_cast<size_t>(count)));
    return p;
  }
  std::vector<std::complex<double>> zeros(int, int, int) const override {
    ++asked;
    return {};
  }
  interp::StateSpace modal_realisation(int) const override {
    ++asked;
    return {(Eigen::MatrixXd(2, 2) << 0, 1, -5, -2).finished(), (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
            (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  }
  std::string realisation_description(int modes) const override {
    return "its two modes (" + std::to_string(modes) + " asked)";
  }
  mutable int asked = 0;

 private:
  int u_, y_;
};

class KnownBlock final : public interp::Cloneable<KnownBlock> {
 public:
  KnownBlock() {
    u_ = declare_input({.name = "u", .value = 0, .doc = "input"});
    a_ = declare_state({.name = "a", .derivative = "da", .output = false});
    b_ = declare_state({.name = "b", .derivative = "db", .output = false});
    y_ = declare_output({.name = "y", .depends_on = interp::no_inputs()});
    out_unit_ = declare_unit({y_});
    declare_unit({derivative_of(a_), derivative_of(b_)});
    response_ = std::make_shared<KnownResponse>(u_, y_);
    last = response_.get();
  }
  void evaluate(int unit, interp::BlockValues& v) override {
    if (unit == out_unit_) {
      v.set(y_, v.get(a_));
      return;
    }
    // Observable form of 1 / (s^2 + 2 s + 5): a' = -2 a + b, b' = -5 a + u.
    v.set(derivative_of(a_), -2 * v.get(a_) + v.get(b_));
    v.set(derivative_of(b_), -5 * v.get(a_) + v.get(u_));
  }
  const interp::AnalyticResponse* analytic() const override { return response_.get(); }
  static inline KnownResponse* last = nullptr;

 private:
  int u_, a_, b_, y_, out_unit_;
  std::shared_ptr<KnownResponse> response_;  // shared by clones: it holds no run state
};

TEST_F(AnalysisCommands, ABlockKnowingItsTransferFunctionAnswersFromIt) {
  interp::register_block({.name = "known_response",
                          .summary = "test: G(s) = 1/(s^2 + 2 s + 5) in closed form",
                          .make = [](const std::vector<std::string>&, std::string&) {
                            return std::unique_ptr<interp::Block>(std::make_unique<KnownBlock>());
                          }});
  ASSERT_TRUE(run("syst g=known_response\nlinearize")) << err();
  EXPECT_NE(out().find("the channel is block g's own"), std::string::npos) << out();
  KnownResponse* g = KnownBlock::last;
  ASSERT_NE(g, nullptr);
  ASSERT_TRUE(run("poles 1")) << err();
  EXPECT_EQ(out(), "-1 ± 2 j\n") << "the pair kept whole";
  EXPECT_EQ(g->asked, 1);
  ASSERT_TRUE(run("zeros")) << err();
  EXPECT_EQ(out(), "no finite zeros\n");
  ASSERT_TRUE(run("bode 0.5 50 20")) << err();
  EXPECT_EQ(g->asked, 22);  // poles, zeros, 20 frequencies
  EXPECT_NE(out().find("from the transfer function"), std::string::npos) << out();
  const std::vector<double> w = results().time;
  for (size_t i = 0; i < w.size(); ++i) {
    const std::complex<double> want = 1.0 / std::complex<double>(5 - w[i] * w[i], 2 * w[i]);
    EXPECT_EQ(results().at(i, 3), want.real());  // exact: evaluated, not linearised
    EXPECT_EQ(results().at(i, 4), want.imag());
  }
  ASSERT_TRUE(run("impulse 5")) << err();
  EXPECT_NE(out().find("by its two modes (20 asked)"), std::string::npos) << out();
  EXPECT_NEAR(results().at(500, 0), 0.5 * std::exp(-2.5) * std::sin(5.0), 1e-13);
  // A channel that is not the block's own (a parameter-free, other output)
  // is linearised like any system.
  ASSERT_TRUE(run("linearize u -> a")) << err();
  EXPECT_EQ(out().find("the channel is block"), std::string::npos) << out();
}

}  // namespace
}  // namespace clyde::test
