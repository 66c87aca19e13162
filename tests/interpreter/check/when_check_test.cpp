// What the checker says about WHEN statements: only the states of the
// WHEN's own continuous system are reset, conditions are locatable
// relations, and the sections and system kinds where a WHEN may stand.
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class WhenCheck : public SessionTest {
 protected:
  std::string errors_of(const std::string& text) {
    write("sys.t", text);
    EXPECT_FALSE(run("syst sys"));
    return err();
  }
};

TEST_F(WhenCheck, OnlyStatesAreReset) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM s
INPUT u
STATE x
DER dx
dx = u
y = x
WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
k: 3
END
)"),
            R"(sys.t:7:17: error: 'y' is a computed variable, not a state; a WHEN resets states only
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                  ^
note: the states of s: x
sys.t:7:24: error: 'dx' is the derivative of 'x', not a state; a WHEN resets states only
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                         ^~
note: the states of s: x
sys.t:7:32: error: 'u' is an input, not a state; a WHEN resets states only
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                                 ^
note: the states of s: x
sys.t:7:39: error: 'k' is a parameter, not a state; a WHEN resets states only
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                                        ^
note: the states of s: x
sys.t:7:46: error: undefined name 'q' (did you mean 'x'?); a WHEN resets the states of its system
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                                               ^
sys.t:7:60: error: 'x' is reset twice by this WHEN
  WHEN x > 1 THEN y = 0, dx = 1, u = 0, k = 2, q = 1, x = 0, x = 1
                                                             ^
)");
}

TEST_F(WhenCheck, ConditionsAreRelationsTheSolverCanLocate) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
dx = 1
WHEN x == 1 THEN x = 0
WHEN x + 1 THEN x = 0
WHEN x > 1 AND (x < 3 OR sin(x)) THEN x = zz
END
)"),
            R"(sys.t:5:6: error: a WHEN condition cannot use '==' or '<>': an equality holds only at an instant the solver cannot stop on
  WHEN x == 1 THEN x = 0
       ^~~~~~
note: write the crossing as a relation: 'WHEN x >= 1 THEN ...' fires when x reaches 1
sys.t:6:6: error: a WHEN condition is a relation (<, <=, >, >=) or relations joined by AND, OR and NOT
  WHEN x + 1 THEN x = 0
       ^~~~~
note: e.g. 'WHEN h < 0 AND v < 0 THEN v = -e*v'
sys.t:7:26: error: a WHEN condition is a relation (<, <=, >, >=) or relations joined by AND, OR and NOT
  WHEN x > 1 AND (x < 3 OR sin(x)) THEN x = zz
                           ^~~~~~
note: e.g. 'WHEN h < 0 AND v < 0 THEN v = -e*v'
sys.t:7:43: error: undefined name 'zz'
  WHEN x > 1 AND (x < 3 OR sin(x)) THEN x = zz
                                            ^~
note: give it a value with 'zz: 0' or declare it with 'INPUT zz'
)");
}

TEST_F(WhenCheck, AWhenBelongsAfterInitialInAContinuousSystem) {
  const std::string err = errors_of(R"(DISCRETE SYSTEM d
STATE x
NEW nx
TIME t
TSAMP ts
nx = x
ts = t + 1
WHEN x > 1 THEN x = 0
END

CONTINUOUS SYSTEM c
STATE x
DER dx
dx = 1
INITIAL
WHEN x > 1 THEN x = 0
SORT
WHEN x[d] > 1 THEN x[d] = 0
END
)");
  EXPECT_NE(err.find("sys.t:8:1: error: WHEN belongs to CONTINUOUS systems: it resets continuous "
                     "states"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("sys.t:16:1: error: WHEN cannot stand among the INITIAL statements"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("sys.t:18:6: error: only a CONNECTING SYSTEM can name another system's "
                     "variable 'x[d]'"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("sys.t:18:20: error: a WHEN resets states of its own system, not 'x[d]'"),
            std::string::npos)
      << err;
}

TEST_F(WhenCheck, AConditionThatCannotChangeIsRefused) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
dx = 1
WHEN k > 1 THEN x = 0
k: 2
END
)"),
            R"(sys.t:5:6: error: this WHEN condition cannot change during a run: it depends on no state, input or time
  WHEN k > 1 THEN x = 0
       ^~~~~
note: a WHEN fires when its condition becomes true, e.g. 'WHEN h < 0'
)");
}

}  // namespace
}  // namespace clyde::test
