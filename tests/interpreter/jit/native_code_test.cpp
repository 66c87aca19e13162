// The JIT (interpreter/jit) against the tape's interpreter: every operation
// of ops/op_table.hpp compiled gives the interpreter's bits, on values that
// take every branch and on the IEEE specials; block calls run through the
// compiled code, and a block's exception reaches run()'s caller; a whole
// model simulated on its compiled tape gives the interpreted run's results
// bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/compile/tape.hpp"
#include "interpreter/jit/native_code.hpp"
#include "interpreter/session/session.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::interp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
// Signs, both zeros, equal pairs, fractions, the extremes, the specials.
const double kValues[] = {-2.5, -1.0, -0.0, 0.0, 0.3, 1.0, 2.0, 7.25, 1e308, -4.9e-324,
                          kInf, -kInf, kNan};
constexpr double kModes[] = {0.0, 1.0, -1.0, 3.0};

// The same bits, or both NaN (a NaN's payload depends on which operand the
// compiler put first, in either evaluator).
bool same_bits(double x, double y) {
  return std::bit_cast<uint64_t>(x) == std::bit_cast<uint64_t>(y) ||
         (std::isnan(x) && std::isnan(y));
}

// One instruction over slots 0..2 (operands), 3 (result), 4 (sincos' cosine).
Instr instruction(Op op) {
  if (op == Op::SinCos) return {op, 3, 0, 0, 4};
  return {op, 3, 0, 1, is_locked(op) ? 0u : 2u};
}

TEST(Jit, TheModuleLoads) {
  std::string why;
  EXPECT_TRUE(jit::available(&why)) << why;
}

TEST(Jit, EveryOperationGivesTheInterpretersBits) {
  for (size_t i = 0; i < op_count; ++i) {
    const Op op = Op(i);
    if (op == Op::Call) continue;  // below, with a block
    Tape interpreted, native;
    interpreted.code = native.code = {instruction(op)};  // `interpreted` is never sealed
    native.seal();
    std::string why;
    ASSERT_TRUE(compile_native(native, &why)) << op_name(op) << ": " << why;
    int cases = 0;
    for (double a : kValues)
      for (double b : kValues)
        for (double c : {-1.5, 0.0, kNan})
          for (double mode : kModes) {
            if (!is_locked(op) && mode != 0) continue;
            double s1[5] = {a, b, c, 0, 0}, s2[5] = {a, b, c, 0, 0};
            run(interpreted, s1, &mode);
            run(native, s2, &mode);
            for (int k = 3; k < 5; ++k)
              EXPECT_TRUE(same_bits(s1[k], s2[k]))
                  << op_name(op) << "(" << a << ", " << b << ", " << c << ") mode " << mode
                  << ": slot " << k << " interpreted " << s1[k] << ", native " << s2[k];
            ++cases;
          }
    EXPECT_GT(cases, 0) << op_name(op);
  }
}

TEST(Jit, ALongTapeGivesTheInterpretersBits) {
  // 2000 operations (above llvm_module.cpp's kOptimisedSize: the other code
  // generation level), each of the plain, locked and sincos ones over slots
  // written before, from 8 inputs, with 3 modes.
  std::mt19937 rng(7);
  constexpr uint32_t kInputs = 8, kOps = 2000;
  std::vector<Op> ops;
  for (size_t i = 0; i < op_count; ++i)
    if (Op(i) != Op::Call) ops.push_back(Op(i));
  Tape interpreted, native;
  uint32_t next = kInputs;
  for (uint32_t k = 0; k < kOps; ++k) {
    const Op op = ops[rng() % ops.size()];
    auto operand = [&] { return static_cast<uint32_t>(rng() % next); };
    Instr in{op, next, operand(), operand(), is_locked(op) ? static_cast<uint32_t>(rng() % 3) : operand()};
    if (op == Op::SinCos) in.c = ++next;
    interpreted.code.push_back(in);
    ++next;
  }
  native.code = interpreted.code;
  native.seal();
  std::string why;
  ASSERT_TRUE(compile_native(native, &why)) << why;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> s1(next), s2;
    std::uniform_real_distribution<double> u(-3, 3);
    for (uint32_t i = 0; i < kInputs; ++i) s1[i] = u(rng);
    s2 = s1;
    const double modes[3] = {0, 1, -1};
    run(interpreted, s1.data(), modes);
    run(native, s2.data(), modes);
    for (uint32_t i = 0; i < next; ++i)
      ASSERT_TRUE(same_bits(s1[i], s2[i])) << "slot " << i << ": " << s1[i] << " against " << s2[i];
  }
}

TEST(Jit, ASlotWrittenAndReadAgainIsTheNewValue) {
  // s1 = s0 + s0; s0 = s1 * s1; s2 = s0 - s1: the second read of s0 is the
  // value the tape wrote, not the one it started with.
  Tape t;
  t.code = {{Op::Add, 1, 0, 0, 0}, {Op::Mul, 0, 1, 1, 0}, {Op::Sub, 2, 0, 1, 0}};
  t.seal();
  ASSERT_TRUE(compile_native(t));
  double s[3] = {1.5, 0, 0};
  run(t, s, nullptr);
  EXPECT_EQ(s[0], 9.0);
  EXPECT_EQ(s[1], 3.0);
  EXPECT_EQ(s[2], 6.0);
}

// y = 2 u, and an exception for a negative u.
class Doubler final : public Block {
 public:
  void evaluate(int, BlockValues& v) override {
    if (v.get(0) < 0) throw std::domain_error("a negative input");
    v.set(1, 2 * v.get(0));
  }
  std::unique_ptr<Block> clone() const override { return std::make_unique<Doubler>(*this); }
};

TEST(Jit, BlockCallsRunFromCompiledCodeAndTheirExceptionsReachTheCaller) {
  // s1 = s0 + 1; block: s2 = 2 s1; s3 = s2 * s2 (read after the call).
  Doubler block;
  const uint32_t slots[] = {1, 2};
  const std::vector<BlockCall> calls = {{&block, 0, slots}};
  Tape t;
  t.calls = &calls;
  t.code = {{Op::Add, 1, 0, 4, 0}, {Op::Call, 0, 0, 0, 0}, {Op::Mul, 3, 2, 2, 0}};
  t.seal();
  ASSERT_TRUE(compile_native(t));
  double s[5] = {2, 0, 0, 0, 1};
  run(t, s, nullptr);
  EXPECT_EQ(s[2], 6.0);
  EXPECT_EQ(s[3], 36.0);
  s[0] = -5;
  EXPECT_THROW(run(t, s, nullptr), std::domain_error);
  // The failure is not left behind for the next run.
  s[0] = 0.5;
  run(t, s, nullptr);
  EXPECT_EQ(s[3], 9.0);
}

TEST(Jit, ATapeChangedAfterSealingIsInterpreted) {
  Tape t;
  t.code = {{Op::Add, 1, 0, 0, 0}};
  t.seal();
  ASSERT_TRUE(compile_native(t));
  t.code.push_back({Op::Neg, 1, 1, 0, 0});  // not sealed again
  double s[2] = {2, 0};
  run(t, s, nullptr);
  EXPECT_EQ(s[1], -4.0);
  EXPECT_FALSE(compile_native(t));
}

// Runs `commands` and returns every stored column of the last run.
std::vector<double> simulate(Session& session, const std::vector<std::string>& commands) {
  for (const std::string& c : commands) EXPECT_TRUE(session.run_line(c, "test", 1)) << c;
  const Results* r = session.results();
  EXPECT_NE(r, nullptr);
  if (!r) return {};
  std::vector<double> all = r->time;
  all.insert(all.end(), r->data.begin(), r->data.end());
  return all;
}

void expect_same_runs(const std::vector<double>& x, const std::vector<double>& y) {
  ASSERT_EQ(x.size(), y.size());
  ASSERT_GT(x.size(), 100u);
  for (size_t i = 0; i < x.size(); ++i)
    ASSERT_TRUE(same_bits(x[i], y[i])) << "value " << i << ": " << x[i] << " against " << y[i];
}

TEST(Jit, TheThreeLinkArmOnItsCompiledTapeIsTheInterpretedRunBitForBit) {
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  std::ostringstream out, err;
  Session session(out, err);
  ASSERT_TRUE(session.run_line("thesis_arm 0.5", "test", 1)) << err.str();
  const std::vector<std::string> run = {"init theta1:0.3 theta2:-0.2 thetadot3:1", "simu 0 2 0.01"};
  // The same model's tape before and after compiling (a fresh session's
  // might already be compiled under CLYDE_JIT=now).
  const bool compiled_already = session.model()->rhs().tier().native() != nullptr;
  const std::vector<double> first = simulate(session, run);
  std::string why;
  ASSERT_TRUE(compile_native(session.model()->rhs(), &why)) << why;
  expect_same_runs(first, simulate(session, run));
  if (compiled_already) GTEST_SKIP() << "CLYDE_JIT=now: both runs were native";
}

TEST(Jit, AModelWithANativeBlockOnItsCompiledTapeIsTheInterpretedRunBitForBit) {
  // The arm block: the tape calls the block.
  blocks::register_all();
  std::ostringstream out, err;
  Session session(out, err);
  ASSERT_TRUE(session.run_line("syst arm", "test", 1)) << err.str();
  const std::vector<Instr>& code = session.model()->rhs().code;
  ASSERT_TRUE(std::any_of(code.begin(), code.end(), [](const Instr& in) { return in.op == Op::Call; }));
  const std::vector<std::string> run = {"init q1:0.4 qd2:-1", "simu 0 1 0.01"};
  const std::vector<double> first = simulate(session, run);
  ASSERT_TRUE(compile_native(session.model()->rhs()));
  expect_same_runs(first, simulate(session, run));
}

}  // namespace
}  // namespace clyde::interp
