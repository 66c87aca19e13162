// The tape against the table of operations (ops/op_table.hpp): each
// operation run on the tape gives what apply() gives, and a locked operation,
// with its mode freshly taken from its operands, gives its plain operation's
// value, so locking changes when a branch may switch, never a value.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "interpreter/compile/tape.hpp"

namespace clyde::interp {
namespace {

// Operand values that take every branch: signs, zero, equal pairs, fractions.
constexpr double kValues[] = {-2.5, -1.0, 0.0, 0.3, 1.0, 2.0};

// Runs `op` alone on a tape: slots 0..2 are the operands, 3 the result.
double run_one(Op op, double a, double b, double c, bool updating) {
  double s[4] = {a, b, c, 0};
  Tape t;
  t.code.push_back({op, 3, 0, 1, is_locked(op) ? 0u : 2u});
  double mode = 0;
  if (updating)
    run_updating(t, s, &mode, nullptr);
  else
    run(t, s, &mode);
  return s[3];
}

bool same(double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); }

TEST(OpTable, EveryOperationHasItsOwnName) {
  std::set<std::string> names;
  for (size_t i = 0; i < op_count; ++i) {
    const std::string name(op_name(Op(i)));
    EXPECT_NE(name, "?");
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(op_name(Op::Count), "?");
}

TEST(OpTable, ThePlainOperationsOfTheTapeAreApply) {
  for (size_t i = 0; i < op_count; ++i) {
    const Op op = Op(i);
    if (op_info(op).kind != OpKind::Plain) continue;
    for (double a : kValues)
      for (double b : kValues)
        for (double c : {-1.5, 4.0})
          EXPECT_TRUE(same(run_one(op, a, b, c, false), apply(op, a, b, c)))
              << op_name(op) << "(" << a << ", " << b << ", " << c << ")";
  }
}

TEST(OpTable, ALockedOperationWithAFreshModeIsItsPlainOperation) {
  int locked = 0;
  for (size_t i = 0; i < op_count; ++i) {
    const Op op = Op(i);
    if (!is_locked(op)) continue;
    ++locked;
    const Op plain = op_info(op).plain;
    EXPECT_EQ(locked_variant(plain), op) << op_name(op);
    for (double a : kValues)
      for (double b : kValues)
        EXPECT_TRUE(same(run_one(op, a, b, 0, true), apply(plain, a, b)))
            << op_name(op) << "(" << a << ", " << b << ")";
  }
  EXPECT_EQ(locked, 11);
  EXPECT_EQ(locked_variant(Op::Add), Op::Count);
  EXPECT_EQ(locked_variant(Op::Count), Op::Count);
}

TEST(OpTable, SinCosWritesBoth) {
  double s[3] = {0.7, 0, 0};
  Tape t;
  t.code.push_back({Op::SinCos, 1, 0, 0, 2});
  run(t, s, nullptr);
  EXPECT_EQ(s[1], std::sin(0.7));
  EXPECT_EQ(s[2], std::cos(0.7));
}

TEST(OpTable, ASealedTapeRunsItsCodeAndStopsAtItsEnd) {
  Tape t;
  t.code = {{Op::Add, 2, 0, 1, 0}, {Op::Mul, 3, 2, 2, 0}};
  double s[4] = {1.5, 2.0, 0, 0};
  t.seal();
  ASSERT_NE(t.sealed(), nullptr);
  run(t, s, nullptr);
  EXPECT_EQ(s[3], 12.25);
  t.code.push_back({Op::Neg, 3, 3, 0, 0});  // grown since: runs its code
  EXPECT_EQ(t.sealed(), nullptr);
  run(t, s, nullptr);
  EXPECT_EQ(s[3], -12.25);
  Tape empty;
  empty.seal();
  run(empty, s, nullptr);  // the end mark alone
  EXPECT_EQ(s[3], -12.25);
}

TEST(OpTable, DisassemblyShowsTheOperandsEachOperationReads) {
  Tape t;
  t.code = {{Op::Neg, 4, 1, 0, 0},
            {Op::Add, 5, 1, 2, 0},
            {Op::MulAdd, 6, 1, 2, 3},
            {Op::AbsM, 7, 1, 0, 0},
            {Op::LtM, 8, 1, 2, 1},
            {Op::SinCos, 9, 1, 0, 10}};
  EXPECT_EQ(disassemble(t),
            "s4 = neg s1\n"
            "s5 = add s1 s2\n"
            "s6 = muladd s1 s2 s3\n"
            "s7 = abs.m s1 m0\n"
            "s8 = lt.m s1 s2 m1\n"
            "s9 = sincos s1 (cos to s10)\n");
}

}  // namespace
}  // namespace clyde::interp
