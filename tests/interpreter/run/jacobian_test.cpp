// Derivatives of the tapes by automatic differentiation: every operation
// against a high-order difference of its double value, a parsed system's
// Jacobian against its hand derivative, and CVODE's Newton iterations with
// the tapes' Jacobian (dense and banded) against its difference quotients.
#include <cmath>
#include <vector>

#include "interpreter/compile/dual_tape.hpp"
#include "interpreter/run/jacobian.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/run/tape_jacobian.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::Op;

// f'(x) by the five-point stencil: error h^4 f^(5) / 30 ~ 1e-13 at h = 1e-3.
template <typename F>
double five_point(F f, double x) {
  const double h = 1e-3;
  return (f(x - 2 * h) - 8 * f(x - h) + 8 * f(x + h) - f(x + 2 * h)) / (12 * h);
}

// One instruction dst = op(s0, s1, s2) over four slots, mode 0 at `mode`.
struct OneOp {
  interp::Tape tape;
  explicit OneOp(Op op) { tape.code.push_back({op, 3, 0, 1, is_locked(op) ? 0u : 2u}); }
  double value(std::array<double, 3> x, double mode) const {
    double s[4] = {x[0], x[1], x[2], 0};
    interp::run(tape, s, &mode);
    return s[3];
  }
  std::array<double, 3> derivative(std::array<double, 3> x, double mode) const {
    interp::DualValue s[4] = {x[0], x[1], x[2], 0.0};
    for (int k = 0; k < 3; ++k) s[k].d[k] = 1;
    interp::CallDerivatives calls;
    interp::run_dual(tape, s, &mode, calls);
    EXPECT_EQ(s[3].v, value(x, mode)) << op_name(tape.code[0].op) << ": the same value";
    return {s[3].d[0], s[3].d[1], s[3].d[2]};
  }
};

bool positive_domain(Op op) {
  return op == Op::Pow || op == Op::Log || op == Op::Log10 || op == Op::Sqrt;
}

TEST(DualTape, EveryOperationMatchesAFivePointDifference) {
  const std::vector<std::array<double, 3>> points = {
      {0.31, 1.27, -0.6}, {0.47, 0.59, 0.8}, {0.73, 2.1, 1.5}, {-0.42, -1.3, 0.35}, {0.2, -0.9, -2.2}};
  int checked = 0;
  for (size_t i = 0; i < interp::op_count; ++i) {
    const Op op = Op(i);
    if (interp::op_info(op).kind == interp::OpKind::Special) continue;
    const int n = interp::op_operands(op);
    const OneOp one(op);
    for (const auto& p : points) {
      if (p[0] < 0 && positive_domain(op)) continue;
      // The mode a locked operation would be in at this point.
      double mode = 0;
      if (is_locked(op)) {
        double modes[1] = {0};
        double s[4] = {p[0], p[1], p[2], 0};
        interp::Tape t = one.tape;
        interp::run_updating(t, s, modes, nullptr);
        mode = modes[0];
      }
      const auto d = one.derivative(p, mode);
      for (int k = 0; k < n; ++k) {
        // Select's condition, a locked operation's mode index (c): not operands.
        auto f = [&](double x) {
          auto q = p;
          q[static_cast<size_t>(k)] = x;
          return one.value(q, mode);
        };
        const double expected = five_point(f, p[static_cast<size_t>(k)]);
        EXPECT_NEAR(d[static_cast<size_t>(k)], expected, 1e-8 * std::max(1.0, std::fabs(expected)))
            << op_name(op) << " d/d operand " << k << " at " << p[0] << ", " << p[1] << ", " << p[2];
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 150);
}

TEST(DualTape, RelationsFloorAndSignHaveZeroDerivative) {
  for (Op op : {Op::Lt, Op::Ge, Op::Eq, Op::And, Op::Not, Op::Floor, Op::Sign, Op::LtM,
                Op::FloorM, Op::SignM}) {
    const auto d = OneOp(op).derivative({1.5, 0.5, 0}, 1);
    EXPECT_EQ(d[0], 0) << op_name(op);
    EXPECT_EQ(d[1], 0) << op_name(op);
  }
}

TEST(DualTape, LockedOperationsDifferentiateTheirLockedBranch) {
  // min locked on its second operand while the first is smaller.
  const auto d = OneOp(Op::MinM).derivative({0.1, 0.5, 0}, 0);
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[1], 1);
  // abs locked positive at a negative operand: the branch is a.
  EXPECT_EQ(OneOp(Op::AbsM).derivative({-0.3, 0, 0}, 1)[0], 1);
  EXPECT_EQ(OneOp(Op::AbsM).derivative({-0.3, 0, 0}, 0)[0], -1);
}

TEST(DualTape, AnInfiniteDerivativeLeavesAZeroTangentZero) {
  interp::DualValue x(0.0);
  x.d[1] = 1;  // moves along direction 1 only
  using std::sqrt;
  const interp::DualValue r = sqrt(x);
  EXPECT_EQ(r.d[0], 0) << "not 0 * inf";
  EXPECT_TRUE(std::isinf(r.d[1]));
}

constexpr const char* kPendulum = R"(CONTINUOUS SYSTEM pend
STATE x v
DER dx dv
OUTPUT y
INPUT u
TIME t
dx = v
dv = -g/l*sin(x) - c*v*abs(v) + u*x^2 + 0.1*t
y = x*v + exp(-x)
u: 0.5
g: 9.81
l: 1.2
c: 0.3
x: 0.4
v: -0.7
END
)";

class Jacobian : public SessionTest {
 protected:
  uint32_t slot(const std::string& name) {
    const interp::Model& m = *session().model();
    return m.variables()[static_cast<size_t>(m.resolve_name(name).front())].slot;
  }
  interp::RunState prepared() {
    interp::RunState st;
    EXPECT_EQ(interp::prepare_run(*session().model(), st, session().parameters(),
                                  session().initial_values(), 0.5),
              "");
    interp::run(session().model()->rhs(), st.slots.data(), st.modes.data());
    interp::run(session().model()->rest(), st.slots.data(), st.modes.data());
    return st;
  }
};

TEST_F(Jacobian, AParsedSystemMatchesItsHandDerivative) {
  write("pend.t", kPendulum);
  ASSERT_TRUE(run("syst pend")) << err();
  interp::RunState st = prepared();
  const std::vector<double> before = st.slots;
  const std::vector<uint32_t> cols = {slot("x"), slot("v"), slot("t"), slot("g"), slot("l"), slot("u")};
  const std::vector<uint32_t> rows = {slot("dx"), slot("dv"), slot("y")};
  interp::JacobianMethod how;
  const Eigen::MatrixXd J = interp::model_jacobian(*session().model(), st, cols, rows, &how);
  EXPECT_EQ(st.slots, before) << "the state is left as it was";
  const double x = 0.4, v = -0.7, g = 9.81, l = 1.2, c = 0.3, u = 0.5;
  Eigen::MatrixXd hand(3, 6);
  hand << 0, 1, 0, 0, 0, 0,
      -g / l * std::cos(x) + 2 * u * x, -2 * c * std::fabs(v), 0.1, -std::sin(x) / l,
      g / (l * l) * std::sin(x), x * x,
      v - std::exp(-x), x, 0, 0, 0, 0;
  EXPECT_LT((J - hand).cwiseAbs().maxCoeff(), 1e-13) << J << "\n\n" << hand;
  EXPECT_TRUE(how.tape_ad);
  EXPECT_TRUE(how.differenced.empty());
  EXPECT_EQ(how.description(), "automatic differentiation of the tapes");
}

// A chain of n masses between springs: df/dy is banded, in the order
// x1 v1 x2 v2 ...: dv_i depends on x_(i-1) three places left (lower 3) and
// on x_(i+1) one place right, as dx_i on v_i (upper 1).
std::string chain_system(int n) {
  std::string s = "CONTINUOUS SYSTEM chain\nSTATE";
  for (int i = 1; i <= n; ++i) s += " x" + std::to_string(i) + " v" + std::to_string(i);
  s += "\nDER";
  for (int i = 1; i <= n; ++i) s += " dx" + std::to_string(i) + " dv" + std::to_string(i);
  s += "\n";
  for (int i = 1; i <= n; ++i) {
    const std::string I = std::to_string(i);
    const std::string left = i == 1 ? "0" : "x" + std::to_string(i - 1);
    const std::string right = i == n ? "0" : "x" + std::to_string(i + 1);
    s += "dx" + I + " = v" + I + "\n";
    s += "dv" + I + " = k*(" + left + " - 2*x" + I + " + " + right + ") - d*v" + I + " - 0.5*x" +
         I + "^3\n";
    s += "x" + I + ": " + std::to_string(0.01 * i * (i % 3)) + "\n";
  }
  s += "k: 400\nd: 0.5\nEND\n";
  return s;
}

// Runs the model's ODE with CVODE BDF from its initial state to t = 2.
struct Solved {
  std::vector<double> y;
  interp::SolverStats stats;
};
Solved solve(const interp::Model& m, bool problem_jacobian) {
  interp::RunState st;
  EXPECT_EQ(interp::prepare_run(m, st, {}, {}, 0), "");
  interp::ModelOde ode(m, st);
  interp::SolverSettings s;
  s.method = interp::Method::Bdf;
  s.rtol = s.atol = 1e-9;
  s.problem_jacobian = problem_jacobian;
  std::vector<double> y;
  for (uint32_t slot : m.state_slots()) y.push_back(st.slots[slot]);
  auto integ = interp::Integrator::create(s, ode, static_cast<int>(y.size()), 0);
  integ->start(0, y.data());
  double t = 0;
  EXPECT_NE(integ->advance(2, 2, t, y.data()), interp::StepStatus::Failed) << integ->failure();
  EXPECT_EQ(t, 2);
  return {y, integ->stats()};
}

TEST_F(Jacobian, CvodeWithTheTapesJacobianAgreesWithDifferenceQuotients) {
  write("pend.t", kPendulum);
  ASSERT_TRUE(run("syst pend")) << err();
  const Solved dq = solve(*session().model(), false), ad = solve(*session().model(), true);
  for (size_t i = 0; i < dq.y.size(); ++i) EXPECT_NEAR(ad.y[i], dq.y[i], 1e-7);
  EXPECT_GT(ad.stats.jacobian_evals, 0);
  // dx = v: x is eliminated from the Newton systems (second_order_lu.hpp).
  EXPECT_EQ(ad.stats.jacobian,
            "automatic differentiation of the tapes, dense, LU of the 1-state Schur complement (1 eliminated)");
  EXPECT_EQ(dq.stats.jacobian, "difference quotients, dense");
}

TEST_F(Jacobian, ABandedSystemGetsTheBandSolverAndTheSameSolution) {
  write("chain.t", chain_system(12));
  ASSERT_TRUE(run("syst chain")) << err();
  const interp::Band band = interp::rhs_band(*session().model());
  EXPECT_EQ(band.lower, 3);
  EXPECT_EQ(band.upper, 1);
  // Thirteen periods of the fastest mode: the two step sequences' global
  // errors (local tolerance 1e-9) differ by some 1e-6.
  const Solved dq = solve(*session().model(), false), ad = solve(*session().model(), true);
  for (size_t i = 0; i < dq.y.size(); ++i) EXPECT_NEAR(ad.y[i], dq.y[i], 1e-4);
  EXPECT_GT(ad.stats.jacobian_evals, 0);
  EXPECT_EQ(ad.stats.jacobian, "automatic differentiation of the tapes, band (lower 3, upper 1)");
}

TEST_F(Jacobian, TheBandedJacobianEqualsTheDenseOne) {
  write("chain.t", chain_system(7));
  ASSERT_TRUE(run("syst chain")) << err();
  const interp::Model& m = *session().model();
  interp::RunState st = prepared();
  interp::ModelOde ode(m, st);
  const int n = static_cast<int>(m.state_slots().size());
  std::vector<double> y(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) y[static_cast<size_t>(i)] = 0.1 * std::sin(i + 1.0);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n), banded = Eigen::MatrixXd::Zero(n, n);
  ASSERT_EQ(ode.jacobian(0.3, y.data(), {dense.data(), 0, n, -1, -1}), 0);
  ASSERT_EQ(ode.jacobian(0.3, y.data(), {banded.data(), 0, n, 3, 1}), 0);
  EXPECT_EQ(dense, banded);
  // And both the hand derivative: dv_i/dx_i = -2k - 1.5 x_i^2.
  EXPECT_DOUBLE_EQ(dense(1, 0), -800 - 1.5 * y[0] * y[0]);
  EXPECT_DOUBLE_EQ(dense(3, 0), 400);
  EXPECT_DOUBLE_EQ(dense(1, 2), 400);
  EXPECT_EQ(dense(4, 0), 0);
}

}  // namespace
}  // namespace clyde::test
