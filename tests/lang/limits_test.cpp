// Huge and deeply nested input: refused with a diagnostic, never a crash or
// a stack overflow. (Their speed is not asserted here -- timings belong in
// benchmarks; ctest's timeout catches a hang. CLYDE_TIMES=1 prints them.)
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include <pthread.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::source;

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The first diagnostic's message, or "" when there is none.
std::string first_message(const Diagnostics& d) { return d.empty() ? "" : d.all()[0].message; }

struct Outcome {
  std::string message;  // of the first error
  size_t errors = 0;
  uint32_t offset = 0;  // of the first error
  bool parsed = false;
};

Outcome expression(const std::string& text) {
  Diagnostics d;
  auto e = parse_expression(source(text), 0, static_cast<uint32_t>(text.size()), d);
  return {first_message(d), d.size(), d.empty() ? 0 : d.all()[0].offset, e != nullptr};
}

// Runs f, printing how long it took when CLYDE_TIMES is set.
void fast(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  if (std::getenv("CLYDE_TIMES")) std::printf("    %.3f s\n", took.count());
}

const std::string kTooDeep = "expression nested too deeply (more than 200 levels)";
const std::string kTooLong = "expression too long (more than 4000 operations in a chain)";

TEST(Limits, TenThousandParentheses) {
  fast([] {
    const Outcome o = expression(repeat("(", 10000) + "x" + repeat(")", 10000));
    EXPECT_EQ(o.message, kTooDeep);
    EXPECT_EQ(o.offset, 200u);  // the 201st '('
    EXPECT_EQ(o.errors, 1u);
  });
  fast([] {
    const Outcome o = expression(repeat("(", 10000));
    EXPECT_EQ(o.message, kTooDeep);
  });
}

TEST(Limits, TwoHundredLevelsAreFine) {
  fast([] {
    EXPECT_TRUE(expression(repeat("(", 200) + "x" + repeat(")", 200)).parsed);
    EXPECT_EQ(expression(repeat("(", 201) + "x" + repeat(")", 201)).message, kTooDeep);
    EXPECT_TRUE(expression(repeat("-", 200) + "x").parsed);
    EXPECT_EQ(expression(repeat("-", 201) + "x").message, kTooDeep);
    EXPECT_TRUE(expression(repeat("f(", 200) + "x" + repeat(")", 200)).parsed);
    EXPECT_TRUE(expression(repeat("IF c THEN 1 ELSE ", 200) + "x").parsed);
    EXPECT_EQ(expression(repeat("IF c THEN 1 ELSE ", 201) + "x").message, kTooDeep);
    // Mixed kinds count together.
    EXPECT_TRUE(expression(repeat("-(", 100) + "x" + repeat(")", 100)).parsed);
    EXPECT_EQ(expression(repeat("-(", 101) + "x" + repeat(")", 101)).message, kTooDeep);
  });
}

TEST(Limits, DeepUnaryIfNotCallsAndExponents) {
  fast([] {
    EXPECT_EQ(expression(repeat("-", 10000) + "x").message, kTooDeep);
    EXPECT_EQ(expression(repeat("+-", 50000) + "x").message, kTooDeep);
    EXPECT_EQ(expression(repeat("NOT ", 10000) + "x").message, kTooDeep);
    EXPECT_EQ(expression(repeat("IF a THEN b ELSE ", 10000) + "c").message, kTooDeep);
    EXPECT_EQ(expression(repeat("IF ", 10000) + "c").message, kTooDeep);
    EXPECT_EQ(expression(repeat("f(", 10000) + "x" + repeat(")", 10000)).message, kTooDeep);
    EXPECT_EQ(expression(repeat("f(1,", 10000)).message, kTooDeep);
    // A sign in an exponent covers the rest of the chain, but the parser
    // takes it as part of one long chain of powers.
    EXPECT_EQ(expression(repeat("2^-", 10000) + "x").message, kTooLong);
    EXPECT_EQ(expression(repeat("x[", 10000)).message, "expected ']' to close '[' at column 2");
  });
}

// Runs f on a thread with a 256 KB stack.
void on_small_stack(const std::function<void()>& f) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, 256 << 10), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&f)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

// Deep input is parsed on a stack of the parser's own, whatever the caller has.
TEST(Limits, TheCallersStackDoesNotLimitNesting) {
  const std::string deep = repeat("(", 200) + "x" + repeat(")", 200);
  const std::string too_deep = repeat("(", 10000) + "x";
  const std::string ifs = repeat("IF a THEN b ELSE ", 200) + "c";
  const std::string system = "continuous system s\ny = " + deep + "\nend\n";
  ast::ExprPtr a, b, c;
  ast::SystemFile f;
  ast::CommandFile g;
  Diagnostics d1, d2, d3, d4, d5;
  on_small_stack([&] {
    a = parse_expression(source(deep), 0, static_cast<uint32_t>(deep.size()), d1);
    b = parse_expression(source(too_deep), 0, static_cast<uint32_t>(too_deep.size()), d2);
    c = parse_expression(source(ifs), 0, static_cast<uint32_t>(ifs.size()), d3);
    f = parse_system_file(source(system), d4);
    g = parse_command_file(source("par a: " + deep + "\n"), d5);
  });
  EXPECT_TRUE(a);
  EXPECT_FALSE(b);
  EXPECT_EQ(first_message(d2), kTooDeep);
  EXPECT_TRUE(c);
  EXPECT_TRUE(d4.empty());
  EXPECT_EQ(f.systems.size(), 1u);
  EXPECT_TRUE(d5.empty());
  EXPECT_EQ(g.commands.size(), 1u);
}

TEST(Limits, LongChains) {
  fast([] {
    const Outcome o = expression("x" + repeat("+x", 99999));
    EXPECT_EQ(o.message, kTooLong);
    EXPECT_EQ(o.offset, 0u);
  });
  fast([] { EXPECT_TRUE(expression("x" + repeat("+x", 4000)).parsed); });  // exactly 4000
  fast([] { EXPECT_EQ(expression("x" + repeat("+x", 4001)).message, kTooLong); });
  fast([] { EXPECT_EQ(expression("x" + repeat("^x", 5000)).message, kTooLong); });
  fast([] { EXPECT_EQ(expression("x" + repeat("*x", 5000)).message, kTooLong); });
  fast([] { EXPECT_EQ(expression("x" + repeat(" OR x", 5000)).message, kTooLong); });
  fast([] {
    EXPECT_EQ(expression("x" + repeat("^-x", 150) + repeat("^x", 5000)).message, kTooLong);
  });
  fast([] {
    // Nesting adds to the depth of a chain inside it.
    EXPECT_EQ(expression(repeat("(", 100) + "x" + repeat("+x", 3950) + repeat(")*y", 100)).message,
              kTooLong);
  });
}

TEST(Limits, TreesAtTheLimitAreBuiltAndDestroyed) {
  fast([] {
    for (const char* op : {"+", "-", "*", "/", "^", "**", " and ", " or "}) {
      const Outcome o = expression(testing::cat("x", repeat(testing::cat(op, "x"), 4000)));
      EXPECT_TRUE(o.parsed) << op << ": " << o.message;
    }
  });
}

TEST(Limits, OneMegabyteIdentifier) {
  const std::string name(1 << 20, 'a');
  fast([&] {
    auto src = source(name);
    Diagnostics d;
    auto e = parse_expression(src, 0, static_cast<uint32_t>(name.size()), d);
    ASSERT_TRUE(e);
    EXPECT_EQ(std::get<ast::Ref>(e->node).name.text.size(), name.size());
  });
  fast([&] {
    const Outcome o = expression(name + " " + name);
    EXPECT_EQ(o.message, "unexpected '" + name.substr(0, 37) + "...' after the expression");
  });
  fast([&] {
    Diagnostics d;
    auto f =
        parse_system_file(source("continuous system s\n" + name + " = " + name + "*2\nend\n"), d);
    EXPECT_TRUE(d.empty());
    ASSERT_EQ(f.systems.size(), 1u);
    std::ostringstream out;
    Diagnostics bad;
    parse_system_file(source("continuous system s\n" + name + " = )\nend\n"), bad);
    print(out, bad);
    EXPECT_LT(out.str().size(), 600u);  // the source line is cut around the caret
  });
  fast([&] {
    Diagnostics d;
    auto f = parse_command_file(source("plot " + name + " 'q" + name + "'\n"), d);
    EXPECT_TRUE(d.empty());
    ASSERT_EQ(f.commands.size(), 1u);
    EXPECT_EQ(f.commands[0].args[1].text.size(), name.size() + 1);
  });
}

TEST(Limits, SystemFiles) {
  fast([] {
    Diagnostics d;
    parse_system_file(source("continuous system s\nx = " + repeat("(", 10000) + "\nend\n"), d);
    EXPECT_EQ(first_message(d), kTooDeep);
    EXPECT_EQ(d.size(), 1u);
  });
  fast([] {
    // A statement continued over 100 000 lines.
    Diagnostics d;
    parse_system_file(source("continuous system s\nx = 1" + repeat(" +\n  1", 100000) + "\nend\n"),
                      d);
    EXPECT_EQ(first_message(d), kTooLong);
    EXPECT_EQ(d.size(), 1u);
  });
  fast([] {
    Diagnostics d;
    auto f = parse_system_file(
        source("continuous system s\n" + repeat("x = a*b + c\n", 20000) + "end\n"), d);
    EXPECT_TRUE(d.empty());
    ASSERT_EQ(f.systems.size(), 1u);
    EXPECT_EQ(f.systems[0].assignments.size(), 20000u);
  });
  fast([] {
    Diagnostics d;
    parse_system_file(source("continuous system s\n" + repeat("x = a*\n)\n", 10000) + "end\n"), d);
    EXPECT_EQ(d.size(), 10000u);
  });
  fast([] {
    Diagnostics d;
    auto f = parse_system_file(source(repeat("discrete system d\nend\n", 10000)), d);
    EXPECT_EQ(f.systems.size(), 10000u);
  });
}

TEST(Limits, Commands) {
  fast([] {
    Diagnostics d;
    auto f = parse_command_file(source("store" + repeat(" x", 100000) + "\n"), d);
    ASSERT_EQ(f.commands.size(), 1u);
    EXPECT_EQ(f.commands[0].args.size(), 100000u);
  });
  fast([] {
    Diagnostics d;
    parse_command_file(source("par a: " + repeat("(", 10000) + "\n"), d);
    EXPECT_EQ(first_message(d), kTooDeep);
  });
  fast([] {
    Diagnostics d;
    parse_command_file(source("par a: 1" + repeat("+1", 100000) + "\n"), d);
    EXPECT_EQ(first_message(d), kTooLong);
  });
}

}  // namespace
}  // namespace clyde
