// Work no derivative needs is done at store points only: a block's unit
// that writes auxiliaries nothing in the right-hand side reads, and a parsed
// system's auxiliary statements, run once per stored row, not once per
// right-hand side; as soon as a derivative reads them they run in every one.
#include <memory>

#include "interpreter/system/block.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

using interp::BlockValues;

// x' = -k x, and the auxiliary a = x^2 in a unit of its own; counts how
// often each unit runs.
class Squarer final : public interp::Cloneable<Squarer> {
 public:
  Squarer() {
    k_ = declare_parameter({.name = "k", .value = 1, .doc = "rate"});
    x_ = declare_state({.name = "x", .value = 1, .doc = "decaying state", .derivative = "dx"});
    a_ = declare_auxiliary({.name = "a", .doc = "x squared"});
    dynamics_ = declare_unit({derivative_of(x_)});
    aux_ = declare_unit({a_});
  }
  void evaluate(int unit, BlockValues& v) override {
    if (unit == aux_) {
      ++aux_evaluations;
      v.set(a_, v.get(x_) * v.get(x_));
      return;
    }
    ++dynamics_evaluations;
    v.set(derivative_of(x_), -v.get(k_) * v.get(x_));
  }
  long aux_evaluations = 0, dynamics_evaluations = 0;

 private:
  int k_, x_, a_, dynamics_, aux_;
};

Squarer* last_squarer = nullptr;  // the instance the last `syst` made

class AuxiliaryUnits : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    interp::register_block({"testsquare", "x' = -k x, a = x^2",
                            [](const std::vector<std::string>&, std::string&) {
                              auto b = std::make_unique<Squarer>();
                              last_squarer = b.get();
                              return b;
                            }});
  }
};

TEST_F(AuxiliaryUnits, ABlocksAuxiliaryUnitRunsOncePerStoredRow) {
  ASSERT_TRUE(run("syst testsquare\nstore x a\nerror 1e-10\nsimu 0 2 0.1")) << err();
  const interp::Results& r = results();
  ASSERT_EQ(r.rows(), 21u);
  EXPECT_GT(r.rhs_calls, 100) << "the run needs many right-hand sides";
  EXPECT_GE(last_squarer->dynamics_evaluations, r.rhs_calls);
  EXPECT_EQ(last_squarer->aux_evaluations, static_cast<long>(r.rows()));
  // Stored values are those of the stored states, exactly.
  const size_t x = static_cast<size_t>(r.column_of("x")), a = static_cast<size_t>(r.column_of("a"));
  for (size_t row = 0; row < r.rows(); ++row) EXPECT_EQ(r.at(row, a), r.at(row, x) * r.at(row, x));
  // disp reads the values of the last stored row.
  ASSERT_TRUE(run("disp a")) << err();
  EXPECT_EQ(out(), "a = " + [&] {
    std::ostringstream s;
    s.precision(10);
    s << r.at(r.rows() - 1, a);
    return s.str();
  }() + "\n");
}

TEST_F(AuxiliaryUnits, AnAuxiliaryADerivativeReadsRunsInEveryRightHandSide) {
  write("follower.t", R"(CONTINUOUS SYSTEM follower
INPUT u
STATE y
DER dy
dy = u - y
END
)");
  write("feed.t", "CONNECTING SYSTEM feed\nu[follower] = a[testsquare]\nEND\n");
  ASSERT_TRUE(run("syst testsquare follower feed\nstore y\nerror 1e-10\nsimu 0 1 0.1")) << err();
  const interp::Results& r = results();
  EXPECT_GE(last_squarer->aux_evaluations, r.rhs_calls);
  // y' = exp(-2t) - y from 0: y = exp(-t) - exp(-2t).
  EXPECT_NEAR(final_value("y"), std::exp(-1.0) - std::exp(-2.0), 1e-8);
}

TEST_F(AuxiliaryUnits, AParsedAuxiliaryNoDerivativeReadsIsOutOfTheRightHandSide) {
  write("decay.t", R"(CONTINUOUS SYSTEM decay
STATE x
DER dx
w = x*x
dx = -x
x: 1
END
)");
  ASSERT_TRUE(run("syst decay\nstore x w\nsimu 0 1 0.1")) << err();
  const interp::Model& m = *session().model();
  int w_statement = -1, dx_statement = -1;
  for (size_t i = 0; i < m.statements().size(); ++i) {
    const std::string& name = m.variables()[m.statements()[i].variable].key;
    if (name == "w") w_statement = static_cast<int>(i);
    if (name == "dx") dx_statement = static_cast<int>(i);
  }
  ASSERT_GE(w_statement, 0);
  ASSERT_GE(dx_statement, 0);
  EXPECT_FALSE(m.in_rhs(w_statement));
  EXPECT_TRUE(m.in_rhs(dx_statement));
  const interp::Results& r = results();
  const size_t x = static_cast<size_t>(r.column_of("x")), w = static_cast<size_t>(r.column_of("w"));
  for (size_t row = 0; row < r.rows(); ++row) EXPECT_EQ(r.at(row, w), r.at(row, x) * r.at(row, x));
}

}  // namespace
}  // namespace clyde::test
