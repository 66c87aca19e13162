// Sorting and compilation: statement order comes from dependencies, not the
// source; common subexpressions are computed once; what depends only on
// parameters runs once per simulation; changing a parameter re-parses nothing.
#include "interpreter/compile/tape.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class Compile : public SessionTest {
 protected:
  const interp::Model& load(const std::string& text) {
    write("sys.t", text);
    EXPECT_TRUE(run("syst sys")) << err();
    return *session().model();
  }
  // A stored variable's value at the first row of the last results.
  double first_value(const std::string& name) {
    const int c = results().column_of(name);
    EXPECT_GE(c, 0) << name;
    return c < 0 ? NAN : results().at(0, static_cast<size_t>(c));
  }
  static int count(const interp::Tape& t, interp::Op op) {
    int n = 0;
    for (const auto& in : t.code) n += in.op == op;
    return n;
  }
};

TEST_F(Compile, StatementsAreSortedByDependency) {
  load(R"(CONTINUOUS SYSTEM s
OUTPUT y
STATE x
DER dx
dx = -y
y = 2*w
w = x + 1
e = y - 1
END
)");
  ASSERT_TRUE(run("list sorted"));
  EXPECT_EQ(out(),
            "rhs      w[s] = x + 1   (sys.t:7)\n"
            "rhs      y[s] = 2*w   (sys.t:6)\n"
            "rhs      dx[s] = -y   (sys.t:5)\n"
            "output   e[s] = y - 1   (sys.t:8)\n");
}

TEST_F(Compile, SortingCrossesSystemsThroughConnections) {
  // b's output feeds a's derivative directly; a's state feeds b.
  load(R"(CONTINUOUS SYSTEM a
INPUT u
STATE x
DER dx
dx = u
END
CONTINUOUS SYSTEM b
INPUT v
OUTPUT z
z = 3*v + 1
END
CONNECTING SYSTEM c
u[a] = z[b] + 0.5
v[b] = x[a]
END
)");
  ASSERT_TRUE(run("list sorted"));
  EXPECT_EQ(out(),
            "rhs      z[b] = 3*v + 1   (sys.t:10)\n"
            "rhs      u[a] = z[b] + 0.5   (sys.t:13)\n"
            "rhs      dx[a] = u   (sys.t:5)\n");
}

TEST_F(Compile, CommonSubexpressionsAreComputedOnce) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x y
DER dx dy
dx = sin(x + y)*2
dy = cos(x + y) - sin(x + y)*2
END
)");
  EXPECT_EQ(count(m.rhs(), interp::Op::Add), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::SinCos), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::Mul), 1) << disassemble(m.rhs());
  EXPECT_EQ(m.rhs().size(), 4u) << disassemble(m.rhs());
}

TEST_F(Compile, ParameterOnlyWorkIsHoistedOutOfTheRightHandSide) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
dx = -4*k*tau*cos(x)*m*l
k: 2
tau: 3
m: 0.5
l: 0.25
END
)");
  // cos(x) times one per-run constant: two operations per evaluation.
  EXPECT_EQ(m.rhs().size(), 2u) << disassemble(m.rhs());
  EXPECT_GE(m.per_run().size(), 3u);
  ASSERT_TRUE(run("error 1e-12\nsimu 0 1\npar k: 0\nsimu")) << err();
  EXPECT_DOUBLE_EQ(final_value("x"), 0.0);
}

TEST_F(Compile, ZeroEntriesFoldAway) {
  // As in the thesis's M(1,2) = 0: products with a zero constant vanish, but
  // a division by a value that may be zero is kept.
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
m12 = 0
dx = (m12*x + 1*x - 0)/(x + 0)
END
)");
  EXPECT_EQ(m.rhs().size(), 1u) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::Div), 1);
}

TEST_F(Compile, ZeroOverAValueFoldsAway) {
  // The cofactors of a matrix with zero entries: 0/DETM is 0, as 0*x is.
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x
DER dx
m12 = 0
mm12 = m12/x
dx = x + mm12*x
END
)");
  EXPECT_EQ(m.rhs().size(), 1u) << disassemble(m.rhs());  // dx = copy x
  EXPECT_EQ(count(m.rhs(), interp::Op::Div), 0);
}

TEST_F(Compile, AnOperationReadOnceJoinsItsReader) {
  // x*y*z is one instruction, with the rounding of (x*y)*z; so are z*y/x
  // and (x + y) + z, and the sum's quotient stays apart (a fused result is
  // not fused again).
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x y z
DER dx dy dz
dx = x*y*z
dy = (x + y + z)/(x - 2)
dz = z*y/x
x: 0.3
y: -1.7
z: 2.9
END
)");
  EXPECT_EQ(count(m.rhs(), interp::Op::MulMul), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::AddAdd), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::MulDiv), 1) << disassemble(m.rhs());
  EXPECT_EQ(m.rhs().size(), 5u) << disassemble(m.rhs());
  // Bit for bit the unfused evaluation, which the DER values show at t = 0.
  ASSERT_TRUE(run("store dx dy dz\nsimu 0 0.1")) << err();
  const double x = 0.3, y = -1.7, z = 2.9;
  EXPECT_EQ(first_value("dx"), x * y * z);
  EXPECT_EQ(first_value("dy"), (x + y + z) / (x - 2));
  EXPECT_EQ(first_value("dz"), z * y / x);
}

TEST_F(Compile, NegationsAndDifferencesJoinTheirReaders) {
  // -(x*y)/z (the cofactor quotients of MQValue) is one instruction, -x/y
  // and z*(x - y) one each; negation is exact, so the fused results are the
  // unfused ones bit for bit.
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x y z
DER dx dy dz
dx = -(x*y)/z
dy = -x/y
dz = z*(x - y)
x: 0.3
y: -1.7
z: 2.9
END
)");
  EXPECT_EQ(count(m.rhs(), interp::Op::MulNegDiv), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::NegDiv), 1) << disassemble(m.rhs());
  EXPECT_EQ(count(m.rhs(), interp::Op::SubMulBy), 1) << disassemble(m.rhs());
  EXPECT_EQ(m.rhs().size(), 3u) << disassemble(m.rhs());
  ASSERT_TRUE(run("store dx dy dz\nsimu 0 0.1")) << err();
  const double x = 0.3, y = -1.7, z = 2.9;
  EXPECT_EQ(first_value("dx"), -(x * y) / z);
  EXPECT_EQ(first_value("dy"), -x / y);
  EXPECT_EQ(first_value("dz"), z * (x - y));
}

TEST_F(Compile, AValueComputedBeforeDeadWorkIsWrittenStraightToItsTarget) {
  // x*y + m12*(x - y) with m12 = 0 ends at the product, with x - y after
  // it: the product writes dx itself, and the difference, computed for dx
  // but dy's value, writes dy: no copy.
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM s
STATE x y
DER dx dy
m12 = 0
dx = x*y + m12*(x - y)
dy = x - y
x: 0.5
y: 2
END
)");
  EXPECT_EQ(count(m.rhs(), interp::Op::Copy), 0) << disassemble(m.rhs());
  EXPECT_EQ(m.rhs().size(), 2u) << disassemble(m.rhs());
  ASSERT_TRUE(run("store dx dy\nsimu 0 0.1")) << err();
  EXPECT_EQ(first_value("dx"), 1.0);
  EXPECT_EQ(first_value("dy"), -1.5);
}

TEST_F(Compile, ChangingAParameterRecompilesNothing) {
  const interp::Model& m = load("CONTINUOUS SYSTEM s\nSTATE x\nDER dx\ndx = -k*x\nk: 1\nx: 1\nEND\n");
  const interp::Model* before = &m;
  ASSERT_TRUE(run("simu 0 1\npar k: 2\nsimu\ninit x: 3\nsimu")) << err();
  EXPECT_EQ(session().model().get(), before);
}

TEST_F(Compile, ConnectionsThatCopyShareTheSlot) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM a
INPUT u
STATE x
DER dx
dx = -u
x: 1
END
CONNECTING SYSTEM c
u[a] = x[a]
END
)");
  EXPECT_EQ(m.rhs().size(), 1u) << disassemble(m.rhs());  // just the negation
  ASSERT_TRUE(run("error 1e-10\nstore x u\nsimu 0 1\n")) << err();
  EXPECT_NEAR(final_value("x"), std::exp(-1.0), 1e-8);
  EXPECT_EQ(final_value("u"), final_value("x"));
}

}  // namespace
}  // namespace clyde::test
