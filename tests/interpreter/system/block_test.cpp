// Native blocks in a model with parsed systems: loaded by `syst`, sorted by
// their declared feedthrough, connected, stored, set with par and init, and
// started once per run.
#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::BlockValues;

// y' = k u, output y (no feedthrough): the test's integrator.
class Integrator final : public interp::Cloneable<Integrator> {
 public:
  Integrator() {
    u_ = declare_input({.name = "u", .value = 0, .doc = "input"});
    k_ = declare_parameter({.name = "k", .value = 1, .min = 0, .doc = "gain"});
    y_ = declare_state({.name = "y", .doc = "output", .derivative = "dy"});
    declare_unit({derivative_of(y_)});
  }
  // Runs only once k has passed its range check.
  std::string on_start(BlockValues&) override {
    ++starts;
    return "";
  }
  void evaluate(int, BlockValues& v) override { v.set(derivative_of(y_), v.get(k_) * v.get(u_)); }
  int starts = 0;

 private:
  int u_, k_, y_;
};

// z = 2 w (direct feedthrough).
class Doubler final : public interp::Cloneable<Doubler> {
 public:
  Doubler() {
    w_ = declare_input({.name = "w", .doc = "input"});
    z_ = declare_output({.name = "z", .doc = "twice the input", .depends_on = interp::on_inputs({w_})});
    declare_unit({z_});
  }
  void evaluate(int, BlockValues& v) override { v.set(z_, 2 * v.get(w_)); }

 private:
  int w_, z_;
};

class Blocks : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    interp::register_block({"testint", "y' = k u", [](const std::vector<std::string>& args,
                                                        std::string& error) -> std::unique_ptr<interp::Block> {
                              if (!args.empty()) {
                                error = "testint takes no arguments";
                                return nullptr;
                              }
                              return std::make_unique<Integrator>();
                            }});
    interp::register_block({"testdouble", "z = 2 w",
                            [](const std::vector<std::string>&, std::string&) {
                              return std::make_unique<Doubler>();
                            }});
  }
};

TEST_F(Blocks, ABlockRunsAloneWithItsDefaults) {
  ASSERT_TRUE(run("syst testint\npar u: 3\nerror 1e-10\nsimu 0 2 1\ndisp y")) << err();
  EXPECT_EQ(out(), "y = 6\n");
  ASSERT_TRUE(run("par k: 0.5\ninit y: 1\nsimu\ndisp y")) << err();
  EXPECT_EQ(out(), "y = 4\n");
}

TEST_F(Blocks, BlocksAndParsedSystemsSortTogether) {
  // A loop through a block's state is no algebraic loop; the doubler's direct
  // feedthrough is ordered after its input.
  write("wires.t", R"(CONNECTING SYSTEM wires
w[testdouble] = y[testint]
u[testint] = 1 - z[testdouble]
END
)");
  ASSERT_TRUE(run("syst testint testdouble wires\nerror 1e-10\nsimu 0 3 1\ndisp y z")) << err();
  // y' = 1 - 2y from 0: y = (1 - exp(-2t))/2.
  const double y = (1 - std::exp(-6.0)) / 2;
  EXPECT_EQ(out(), "y = " + [&] { std::ostringstream s; s.precision(10); s << y; return s.str(); }() +
                       "\nz = " + [&] { std::ostringstream s; s.precision(10); s << 2 * y; return s.str(); }() + "\n");
}

TEST_F(Blocks, InstancesAreNamedInSyst) {
  write("two.t", R"(CONNECTING SYSTEM two
u[a] = 1
u[b] = y[a]
END
)");
  ASSERT_TRUE(run("syst a=testint b=testint two\nerror 1e-10\nsimu 0 2 1\ndisp y[a] y[b]")) << err();
  EXPECT_EQ(out(), "y[a] = 2\ny[b] = 2\n");  // y_b = t^2/2
}

TEST_F(Blocks, ABlockFeedthroughLoopIsReported) {
  write("loop.t", "CONNECTING SYSTEM loop\nw[testdouble] = z[testdouble] + 1\nEND\n");
  EXPECT_FALSE(run("syst testdouble loop"));
  EXPECT_NE(err().find("algebraic loop: "), std::string::npos) << err();
}

TEST_F(Blocks, BlockErrorsNameTheBlock) {
  EXPECT_FALSE(run("syst testint(extra)"));
  EXPECT_NE(err().find("the block testint cannot be made: testint takes no arguments"),
            std::string::npos)
      << err();
  EXPECT_FALSE(run("syst testnt"));
  EXPECT_FALSE(run("syst x=testnt"));
  EXPECT_NE(err().find("no block named 'testnt' (did you mean 'testint'?)"), std::string::npos)
      << err();
  // A value outside the declared range is refused where it is typed.
  EXPECT_FALSE(run("syst testint\npar k: -1"));
  EXPECT_NE(err().find("cmd:2:8: error: testint: k must be >= 0, not -1"), std::string::npos) << err();
  ASSERT_TRUE(run("par k"));
  EXPECT_EQ(out(), "k: 1\n") << "the refused value changed nothing";
}

TEST_F(Blocks, HelpDescribesABlockFromItsDeclarations) {
  ASSERT_TRUE(run("help testint")) << err();
  EXPECT_EQ(out(),
            "testint - y' = k u\n"
            "\n"
            "with no arguments (syst testint):\n"
            "\n"
            "parameters:\n"
            "  name  unit  default  range  description\n"
            "  k     -     1        >= 0   gain\n"
            "\n"
            "inputs:\n"
            "  name  unit  default  description\n"
            "  u     -     0        input\n"
            "\n"
            "states:\n"
            "  name  unit  initial  derivative  output  description\n"
            "  y     -     0        dy          yes     output\n");
  // `help` alone lists the blocks after the commands; a command wins over a block.
  ASSERT_TRUE(run("help"));
  EXPECT_NE(out().find("\n  testint                   y' = k u\n"), std::string::npos) << out();
  EXPECT_FALSE(run("help testin"));
  EXPECT_NE(err().find("(did you mean 'testint'?)"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
