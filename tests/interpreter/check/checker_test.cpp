// What `syst` says about systems that are wrong: every error of a file at
// once, each with file, line, column, the source line and a caret. The
// complete text is pinned, as Lua's errors.lua pins its messages.
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class Checker : public SessionTest {
 protected:
  // Loads `text` as sys.t and returns what syst printed.
  std::string errors_of(const std::string& text) {
    write("sys.t", text);
    EXPECT_FALSE(run("syst sys"));
    return err();
  }
};

TEST_F(Checker, AllErrorsOfAFileAreReportedInOrder) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM proc
INPUT u
OUTPUT y
STATE x z
DER dx
TIME t
dx = (k*u - x)/tau + thet1
dx = 2
y = sinn(x) + max(x) + atan2(x)
u = 3
x = 4
t = 1
k: 1
k: 2
tau: 2*kk
y: 3
END
)"),
            R"(sys.t:4:9: error: 2 states but 1 DER name: state 'z' has no derivative
  STATE x z
          ^
note: DER names pair with STATE names by position
sys.t:7:22: error: undefined name 'thet1'
  dx = (k*u - x)/tau + thet1
                       ^~~~~
note: give it a value with 'thet1: 0' or declare it with 'INPUT thet1'
sys.t:8:1: error: 'dx' is assigned twice (first at line 7)
  dx = 2
  ^~
sys.t:9:5: error: unknown function 'sinn' (did you mean 'sin'?)
  y = sinn(x) + max(x) + atan2(x)
      ^~~~
sys.t:9:15: error: 'max' takes at least 2 arguments, not 1
  y = sinn(x) + max(x) + atan2(x)
                ^~~~~~
sys.t:9:24: error: 'atan2' takes 2 arguments, not 1
  y = sinn(x) + max(x) + atan2(x)
                         ^~~~~~~~
sys.t:10:1: error: cannot assign the input 'u'; inputs are set by a CONNECTING SYSTEM
  u = 3
  ^
sys.t:11:1: error: cannot assign the state 'x'; assign its derivative 'dx' instead
  x = 4
  ^
sys.t:12:1: error: cannot assign the time variable 't'
  t = 1
  ^
sys.t:14:1: error: 'k' is given a value twice (first at line 13)
  k: 2
  ^
sys.t:15:8: error: 'kk' is not a constant; a value must be a constant expression (use INITIAL statements for values derived from parameters)
  tau: 2*kk
         ^~
sys.t:16:1: error: 'y' is an output, computed by the system; it cannot be given a value
  y: 3
  ^
)");
}

TEST_F(Checker, ATypoSuggestsTheNearestName) {
  EXPECT_EQ(errors_of("CONTINUOUS SYSTEM s\nSTATE theta1\nDER d1\nd1 = -thetta1\nEND\n"),
            "sys.t:4:7: error: undefined name 'thetta1' (did you mean 'theta1'?)\n"
            "  d1 = -thetta1\n"
            "        ^~~~~~~\n"
            "note: give it a value with 'thetta1: 0' or declare it with 'INPUT thetta1'\n");
}

TEST_F(Checker, DeclarationsMustPairUp) {
  EXPECT_EQ(errors_of("CONTINUOUS SYSTEM s\nSTATE x\nDER dx dy\ndx = 1\ndy = 2\nEND\n"),
            "sys.t:3:8: error: 2 DER names but 1 state: 'dy' has no state\n"
            "  DER dx dy\n"
            "         ^~\n"
            "note: DER names pair with STATE names by position\n");
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nSTATE x\nDER dx\nEND\n")
                .find("sys.t:3:5: error: the derivative 'dx' of state 'x' is never assigned"),
            std::string::npos);
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nOUTPUT y\nEND\n")
                .find("sys.t:2:8: error: the output 'y' is never assigned"),
            std::string::npos);
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nSTATE x\nINPUT x\nDER dx\ndx = 1\nEND\n")
                .find("sys.t:3:7: error: 'x' is declared twice (as INPUT here, first at line 2)"),
            std::string::npos);
}

TEST_F(Checker, KindsOfSystemKeepTheirOwnDeclarations) {
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nSTATE x\nNEW nx\nnx = 1\nEND\n")
                .find("sys.t:3:1: error: NEW belongs to DISCRETE systems"),
            std::string::npos);
  EXPECT_NE(errors_of("DISCRETE SYSTEM s\nSTATE x\nNEW nx\nnx = x\nEND\n")
                .find("sys.t:1:17: error: DISCRETE SYSTEM s has no TSAMP variable"),
            std::string::npos);
  EXPECT_NE(errors_of("CONNECTING SYSTEM c\nSTATE x\nEND\n")
                .find("sys.t:2:1: error: a CONNECTING SYSTEM declares only TIME, not STATE"),
            std::string::npos);
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nOUTPUT y\ny = u[other]\nEND\n")
                .find("error: only a CONNECTING SYSTEM can name another system's variable 'u[other]'"),
            std::string::npos);
}

TEST_F(Checker, InitialStatementsUseOnlyWhatIsKnownBeforeTheRun) {
  EXPECT_NE(errors_of("CONTINUOUS SYSTEM s\nINPUT u\nSTATE x\nDER dx\nINITIAL\nk = 2*u\nSORT\n"
                      "dx = k\nu: 0\nEND\n")
                .find("sys.t:6:7: error: INITIAL statements run once before the simulation and "
                      "cannot use 'u', an input that changes during it"),
            std::string::npos);
}

TEST_F(Checker, AnAlgebraicLoopIsShownWholeAcrossSystems) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM a
INPUT u
OUTPUT y
y = 2*w
w = u + 1
END
CONTINUOUS SYSTEM b
INPUT v
OUTPUT z
STATE s
DER ds
ds = -s
z = v*3 + s
END
CONNECTING SYSTEM c
v[b] = y[a]
u[a] = z[b] + 1
END
)"),
            "sys.t:4:1: error: algebraic loop: y -> z -> u -> w -> y (sys.t:4, :13, :17, :5)\n"
            "  y = 2*w\n"
            "  ^\n"
            "note: each of these needs the one before it at the same instant, with no state in "
            "between; break the loop with a state (e.g. a fast first-order lag) or solve it by "
            "hand\n");
}

TEST_F(Checker, AStateBreaksWhatWouldOtherwiseBeALoop) {
  write("sys.t", R"(CONTINUOUS SYSTEM a
INPUT u
OUTPUT y
STATE x
DER dx
dx = u - x
y = x
END
CONNECTING SYSTEM c
u[a] = -y[a]
END
)");
  EXPECT_TRUE(run("syst sys")) << err();
}

TEST_F(Checker, ConnectionsNameRealSystemsAndInputs) {
  EXPECT_EQ(errors_of(R"(CONTINUOUS SYSTEM a
INPUT u
OUTPUT y
STATE x
DER dx
dx = u
y = x
END
CONNECTING SYSTEM c
u[aa] = y[a]
x[a] = 1
u[a] = yy[a]
END
)"),
            R"(sys.t:10:3: error: no system named 'aa' (did you mean 'a'?)
  u[aa] = y[a]
    ^~
note: loaded: a, c
sys.t:11:1: error: 'x[a]' is a state, not an input; a connecting system assigns inputs only
  x[a] = 1
  ^
sys.t:12:8: error: a has no variable 'yy' (did you mean 'y'?)
  u[a] = yy[a]
         ^~
)");
  EXPECT_EQ(errors_of("CONTINUOUS SYSTEM a\nINPUT u\nOUTPUT y\ny = 2*u\nEND\n"),
            "sys.t:2:7: error: the input 'u' of CONTINUOUS SYSTEM a is not connected and has no "
            "default\n"
            "  INPUT u\n"
            "        ^\n"
            "note: connect it in a CONNECTING SYSTEM ('u[a] = ...') or give it a default ('u: 0')\n");
}

TEST_F(Checker, AFailedSystLeavesTheSessionAsItWas) {
  write("good.t", "CONTINUOUS SYSTEM good\nSTATE x\nDER dx\ndx = -x\nx: 1\nEND\n");
  write("bad.t", "CONTINUOUS SYSTEM bad\nSTATE x\nDER dx\ndx = -y\nEND\n");
  ASSERT_TRUE(run("syst good\npar")) << err();
  EXPECT_FALSE(run("syst bad"));
  ASSERT_TRUE(run("error 1e-10\nsimu 0 1\ndisp x")) << err();
  EXPECT_EQ(out(), "x = 0.3678794412\n");
}

}  // namespace
}  // namespace clyde::test
