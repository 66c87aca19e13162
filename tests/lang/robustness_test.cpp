// Random token soup through every entry point: the parser reports or
// accepts, and never crashes (run under the sanitizers too).
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string_view>

#include "lang/argument_forms.hpp"
#include "parse_test_util.hpp"

namespace clyde {
namespace {

using namespace std::literals;

const std::string_view kPieces[] = {
    "continuous system s\n", "discrete system d\n", "connecting system c\n", "end\n", "END",
    "input ", "output ", "state ", "der ", "new ", "time ", "tsamp ", "initial\n", "sort\n",
    "x", "y1", "Theta", "_", "1", "2.5", ".5", "1e-3", "1e999", "3x", "1.2.3", " = ", ":", "=",
    "==", "<", "<=", "<>", ">", ">=", "+", "-", "*", "/", "^", "**", "(", ")", "[", "]", ",",
    " IF ", " THEN ", " ELSE ", " AND ", " OR ", " NOT ", " ", "\t", "\n", "\r\n", "\r",
    "\" comment\n", "\"", "'", "''", "'q w'", "par ", "m3: ", "k[pi]: ", "\x01", "\xce\xb8",
    "\0"sv, "\x7f", "sin(", "f()", "x[s]", "for ", "next ", "if ", " goto ", "label ", "let ",
    "write ", " to ", " step ", "$", "$$", "${", "}", "a=", "arm(", ".csv"};

std::string soup(std::mt19937& rng, int pieces) {
  std::uniform_int_distribution<size_t> pick(0, std::size(kPieces) - 1);
  std::string s;
  for (int i = 0; i < pieces; ++i) s += kPieces[pick(rng)];
  return s;
}

TEST(Robustness, RandomTokenSoup) {
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<int> length(0, 60);
  for (int round = 0; round < 3000; ++round) {
    const std::string text = soup(rng, length(rng));
    auto src = testing::source(text);
    Diagnostics d;
    parse_system_file(src, d);
    parse_command_file(src, d);
    parse_expression(src, 0, static_cast<uint32_t>(text.size()), d);
    parse_expression(src, static_cast<uint32_t>(text.size() / 2),
                     static_cast<uint32_t>(text.size()), d);
    const auto n = static_cast<uint32_t>(text.size());
    (void)parse_reference(src, 0, n, d);
    (void)parse_plot_item(src, 0, n, d);
    (void)parse_block_spec(src, 0, n, d);
    (void)parse_word_template(src, 0, n, d);
    (void)testing::printed(d);  // every diagnostic prints
    for (const Diagnostic& diag : d.all()) {
      EXPECT_LE(diag.offset, text.size());
      EXPECT_FALSE(diag.message.empty());
    }
  }
}

// A random valid system file parses without errors, whatever the nesting.
TEST(Robustness, RandomValidExpressions) {
  std::mt19937 rng(7);
  const char* const ops[] = {"+", "-", "*", "/", "^", "**", " AND ", " OR "};
  const char* const rels[] = {"<", "<=", ">", ">=", "==", "<>"};
  std::function<std::string(int)> gen = [&](int depth) -> std::string {
    std::uniform_int_distribution<int> kind(0, depth > 6 ? 1 : 8);
    switch (kind(rng)) {
      case 0: return "x";
      case 1: return "2.5";
      case 2: return "(" + gen(depth + 1) + ")" + ops[rng() % 8] + "(" + gen(depth + 1) + ")";
      case 3: return "(" + gen(depth + 1) + ")";
      case 4: return "-(" + gen(depth + 1) + ")";
      case 5: return "f(" + gen(depth + 1) + ", " + gen(depth + 1) + ")";
      case 6:
        return "IF (" + gen(depth + 1) + ")" + rels[rng() % 6] + "(" + gen(depth + 1) +
               ") THEN " + gen(depth + 1) + " ELSE " + gen(depth + 1);
      case 7: return "NOT (" + gen(depth + 1) + ")";
      default: return "y[s]";
    }
  };
  for (int round = 0; round < 300; ++round) {
    const std::string e = gen(0);
    auto p = testing::system_file("continuous system s\nz = " + e + "\nend\n");
    EXPECT_EQ(p.errors, "") << e;
  }
}

}  // namespace
}  // namespace clyde
