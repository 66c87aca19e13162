// Native blocks in a model with parsed systems: loaded by `syst`, sorted by
// their declared feedthrough, connected, stored, set with par and init, and
// started once per run.
#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::BlockValues;
using interp::BlockVarKind;

// y' = k u, output y (no feedthrough): the test's integrator.
class Integrator final : public interp::Block {
 public:
  Integrator() {
    u_ = add({"u", BlockVarKind::Input, 0, true, "", "input", -1, false});
    k_ = add({"k", BlockVarKind::Parameter, 1, true, "", "gain", -1, false});
    y_ = add_state("y", 0, "", "output", "dy");
    add_unit({u_, k_}, {variables()[y_].paired});
  }
  std::string start(BlockValues& v) override {
    ++starts;
    return v.get(k_) < 0 ? "k must not be negative" : "";
  }
  void evaluate(int, BlockValues& v) override { v.set(variables()[y_].paired, v.get(k_) * v.get(u_)); }
  int starts = 0;

 private:
  int u_, k_, y_;
};

// z = 2 w (direct feedthrough).
class Doubler final : public interp::Block {
 public:
  Doubler() {
    w_ = add({"w", BlockVarKind::Input, 0, false, "", "input", -1, false});
    z_ = add({"z", BlockVarKind::Output, 0, false, "", "twice the input", -1, false});
    add_unit({w_}, {z_});
  }
  std::string start(BlockValues&) override { return ""; }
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
  ASSERT_TRUE(run("syst testint\npar k: -1"));
  EXPECT_FALSE(run("simu 0 1"));
  EXPECT_NE(err().find("testint: k must not be negative"), std::string::npos) << err();
}

}  // namespace
}  // namespace clyde::test
