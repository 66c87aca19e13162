// How WHEN statements are compiled: the condition goes to the right-hand
// side with what it reads (so its relations are located), shares a relation
// with the statements, and the modes keep the source text events quote.
#include "interpreter/compile/tape.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class WhenCompile : public SessionTest {
 protected:
  const interp::Model& load(const std::string& text) {
    write("sys.t", text);
    EXPECT_TRUE(run("syst sys")) << err();
    return *session().model();
  }
};

TEST_F(WhenCompile, WhatTheConditionReadsMovesToTheRightHandSide) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
dx = 1
shown = 2*x
WHEN shown > 1 THEN x = 0
END
)");
  ASSERT_TRUE(run("list sorted"));
  EXPECT_EQ(out(),
            "rhs      dx[s] = 1   (sys.t:4)\n"
            "rhs      shown[s] = 2*x   (sys.t:5)\n");
  ASSERT_EQ(m.whens().size(), 1u);
  ASSERT_EQ(m.modes().size(), 1u);
  EXPECT_EQ(m.mode_description(0), "shown > 1 in the WHEN at sys.t:6");
  EXPECT_EQ(m.when_description(0), "WHEN shown > 1 (sys.t:6)");
  EXPECT_TRUE(m.whens()[0].resets_its_condition);
}

TEST_F(WhenCompile, ARelationSharedWithAStatementIsOneMode) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
TIME t
dx = IF x <   1 THEN 1 ELSE 2
WHEN x < 1 AND t > 3 THEN x = 0
END
)");
  ASSERT_EQ(m.modes().size(), 2u);
  // Quoted on one line, runs of blanks as one.
  EXPECT_EQ(m.mode_description(0), "x < 1 in dx[s] (sys.t:5)");
  EXPECT_EQ(m.mode_description(1), "t > 3 in the WHEN at sys.t:6");
  EXPECT_TRUE(m.whens()[0].resets_its_condition);
}

TEST_F(WhenCompile, ModesQuoteTheirCalls) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE a
DER da
TIME t
da = abs(t - 1) + mod(t,
                      0.5)
END
)");
  ASSERT_EQ(m.modes().size(), 2u);
  EXPECT_EQ(m.mode_description(0), "abs(t - 1) in da[s] (sys.t:5)");
  EXPECT_EQ(m.mode_description(1), "mod(t, 0.5) in da[s] (sys.t:5)");
}

TEST_F(WhenCompile, AOneShotConditionDoesNotDependOnItsResets) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
TIME t
dx = 1
WHEN t > 1 THEN x = 0
END
)");
  ASSERT_EQ(m.whens().size(), 1u);
  EXPECT_FALSE(m.whens()[0].resets_its_condition);
  ASSERT_EQ(m.whens()[0].resets.size(), 1u);
  EXPECT_EQ(m.whens()[0].resets[0].state, 0);
}

}  // namespace
}  // namespace clyde::test
