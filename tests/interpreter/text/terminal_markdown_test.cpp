// Markdown for a terminal (what `help` prints) and two aligned columns
// (what `help` lists).
#include <gtest/gtest.h>

#include "interpreter/text/terminal_markdown.hpp"

namespace clyde::interp {
namespace {

TEST(TerminalMarkdown, InlineMarkupBecomesPlainWords) {
  EXPECT_EQ(strip_inline_markup("`simu T0 T1` runs"), "simu T0 T1 runs");
  EXPECT_EQ(strip_inline_markup("see [blocks.md](blocks.md)."), "see blocks.md.");
  EXPECT_EQ(strip_inline_markup("*not* **this**"), "not this");
  // Inside code and inside words, marks are text.
  EXPECT_EQ(strip_inline_markup("`a*b` and M_1_1"), "a*b and M_1_1");
  // An unclosed mark is kept rather than eating the rest.
  EXPECT_EQ(strip_inline_markup("a ` b"), "a ` b");
}

TEST(TerminalMarkdown, HeadingsAreUnderlinedAndParagraphsRewrapped) {
  const std::string md =
      "## simu — simulate\n\n`simu T0 T1` simulates\nfrom T0 to T1.\n\n"
      "<!-- a comment\nover lines -->\nNext paragraph.\n";
  EXPECT_EQ(render_markdown(md),
            "simu — simulate\n---------------\n\nsimu T0 T1 simulates from T0 to T1.\n\n"
            "Next paragraph.\n");
  // Wrapped at the width, words whole.
  EXPECT_EQ(render_markdown("aaa bbb ccc ddd", 8), "aaa bbb\nccc ddd\n");
}

TEST(TerminalMarkdown, CodeIsIndentedAsWrittenAndFilesAreNamed) {
  const std::string md =
      "Text.\n\n```clyde file=decay.t\nSTATE x\n`kept`  *as is*\n```\n\n```session\n> disp x\n```\n";
  EXPECT_EQ(render_markdown(md),
            "Text.\n\ndecay.t:\n    STATE x\n    `kept`  *as is*\n\n    > disp x\n");
}

TEST(TerminalMarkdown, ListItemsHangUnderTheirMarker) {
  EXPECT_EQ(render_markdown("- one two\n  three\n- four\n", 12),
            "  - one two\n    three\n  - four\n");
  EXPECT_EQ(render_markdown("1. first\n2. second\n"), "  1. first\n  2. second\n");
}

TEST(TwoColumns, DescriptionsShareOneColumnAndWrapInIt) {
  EXPECT_EQ(two_columns({{"par", "set parameters"}, {"simu [T0 T1 [DT]]", "simulate"}}, 2, 8, 40),
            "  par     set parameters\n"
            "  simu [T0 T1 [DT]]\n"
            "          simulate\n");
  EXPECT_EQ(two_columns({{"a", "one two three four"}}, 2, 4, 16), "  a   one two\n      three four\n");
}

}  // namespace
}  // namespace clyde::interp
