// WHEN statements: the tree they parse to, their places, continuation after
// ',' and THEN, and the syntax errors of malformed ones.
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::dump;
using testing::system_errors;
using testing::system_file;

TEST(When, ParsesConditionAndResets) {
  auto p = system_file(R"(CONTINUOUS SYSTEM ball
STATE h v
DER dh dv
dh = v
dv = -9.81
WHEN h < 0 AND NOT v >= 0 THEN v = -e*v, h = 0
when x > 1 or t > 2 then h = max(h, 1)
END
)");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "continuous ball\n"
            "  state h v\n"
            "  der dh dv\n"
            "  dh = v\n"
            "  dv = (- 9.81)\n"
            "  when (and (< h 0) (not (>= v 0))) then v = (* (- e) v), h = 0\n"
            "  when (or (> x 1) (> t 2)) then h = (max() h 1)\n");
}

TEST(When, Places) {
  const std::string text = "CONTINUOUS SYSTEM s\nSTATE x\nDER dx\ndx = 1\n  WHEN x > 1 THEN x = 0\nEND\n";
  auto p = system_file(text);
  ASSERT_EQ(p.errors, "");
  const ast::When& w = p.file.systems.at(0).whens.at(0);
  EXPECT_EQ(w.offset, text.find("WHEN"));
  EXPECT_EQ(w.condition.offset, text.find("x > 1"));
  EXPECT_EQ(w.condition.end, text.find(" THEN"));
  EXPECT_EQ(w.resets.at(0).offset, text.find("x = 0"));
}

TEST(When, ContinuesAfterACommaOrThen) {
  auto p = system_file(R"(CONTINUOUS SYSTEM s
STATE x n
DER dx dn
dx = 1
dn = 0
WHEN x >= 1 THEN
  x = 0,
  n = n + 1
END
)");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.file.systems.at(0).whens.at(0).resets.size(), 2u);
  // Not into the next statement's keyword.
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nWHEN x > 1 THEN\nWHEN x > 2 THEN x = 0\nEND\n"),
            "t.t:2:16: error: expected a state to reset after 'THEN'\n"
            "  WHEN x > 1 THEN\n"
            "                 ^\n");
}

TEST(When, InitialSectionIsRecorded) {
  auto p = system_file("CONTINUOUS SYSTEM s\nINITIAL\nWHEN x > 1 THEN x = 0\nSORT\nEND\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(p.file.systems.at(0).whens.at(0).section, ast::Section::Initial);
}

TEST(When, MalformedOnesSayWhatWasExpected) {
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nWHEN h < 0 v = 1\nEND\n"),
            "t.t:2:12: error: expected 'THEN' after the condition of 'WHEN' (WHEN condition THEN "
            "state = value)\n"
            "  WHEN h < 0 v = 1\n"
            "             ^\n");
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nWHEN THEN v = 1\nEND\n"),
            "t.t:2:6: error: expected a condition after 'WHEN'\n"
            "  WHEN THEN v = 1\n"
            "       ^~~~\n");
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nWHEN h < 0 THEN v -0.8*v\nEND\n"),
            "t.t:2:19: error: expected '=' after 'v'\n"
            "  WHEN h < 0 THEN v -0.8*v\n"
            "                    ^\n");
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nWHEN h < 0 THEN v = -v,\nEND\n"),
            "t.t:2:24: error: expected a state to reset after ','\n"
            "  WHEN h < 0 THEN v = -v,\n"
            "                         ^\n");
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nEND\nWHEN h < 0 THEN v = 0\n"),
            "t.t:3:1: error: expected CONTINUOUS SYSTEM, DISCRETE SYSTEM or CONNECTING SYSTEM\n"
            "  WHEN h < 0 THEN v = 0\n"
            "  ^~~~\n");
  // WHEN is a keyword now.
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM s\nwhen = 1\nEND\n"),
            "t.t:2:1: error: 'when' is a keyword and cannot name a variable\n"
            "  when = 1\n"
            "  ^~~~\n");
}

}  // namespace
}  // namespace clyde
