// Malformed system files: the exact printed diagnostics, one per bad line,
// recovery at the next line, and which systems survive.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::dump;
using testing::system_errors;
using testing::system_file;

// A body line inside a system that is otherwise fine.
std::string body_error(const std::string& line) {
  return system_errors("continuous system s\n" + line + "\nend\n");
}

TEST(SystemErrors, Statements) {
  EXPECT_EQ(body_error("x = a +"),
            "t.t:2:8: error: expected an expression after '+'\n  x = a +\n         ^\n");
  EXPECT_EQ(body_error("x = a + \" comment"),
            "t.t:2:8: error: expected an expression after '+'\n  x = a + \" comment\n         ^\n");
  EXPECT_EQ(body_error("y = sin(x + (1 - z)"),
            "t.t:2:20: error: expected ')' to close '(' at column 8\n  y = sin(x + (1 - z)\n"
            "                     ^\n");
  EXPECT_EQ(
      body_error("y = 2 x"),
      "t.t:2:7: error: unexpected 'x' after the end of the statement\n  y = 2 x\n        ^\n");
  EXPECT_EQ(body_error("x y = 1"),
            "t.t:2:3: error: expected '=' or ':' after 'x'\n  x y = 1\n    ^\n");
  EXPECT_EQ(body_error("x"), "t.t:2:2: error: expected '=' or ':' after 'x'\n  x\n   ^\n");
  EXPECT_EQ(body_error("x[s] 3"),
            "t.t:2:6: error: expected '=' or ':' after 'x[s]'\n  x[s] 3\n       ^\n");
  EXPECT_EQ(body_error("x == 1"),
            "t.t:2:3: error: expected '=' or ':' after 'x'\n  x == 1\n    ^~\n");
  EXPECT_EQ(body_error("x ="), "t.t:2:4: error: expected an expression after '='\n  x =\n     ^\n");
  EXPECT_EQ(body_error("k:"), "t.t:2:3: error: expected an expression after ':'\n  k:\n    ^\n");
  EXPECT_EQ(body_error("x[ = 1"),
            "t.t:2:4: error: expected a system name after '['\n  x[ = 1\n     ^\n");
  EXPECT_EQ(body_error("x[s = 1"),
            "t.t:2:5: error: expected ']' to close '[' at column 2\n  x[s = 1\n      ^\n");
  EXPECT_EQ(body_error("x = a < b < c"),
            "t.t:2:11: error: relations do not chain; use AND\n  x = a < b < c\n            ^\n");
  EXPECT_EQ(body_error("u = IF v < 0 THEN 1"),
            "t.t:2:20: error: expected 'ELSE' to complete 'IF' at column 5 (every IF needs an "
            "ELSE)\n  u = IF v < 0 THEN 1\n                     ^\n");
  EXPECT_EQ(body_error("3 = x"),
            "t.t:2:1: error: unexpected '3' at the start of a statement\n  3 = x\n  ^\n");
  EXPECT_EQ(body_error("x = a\n  + b"),
            "t.t:3:3: error: unexpected '+' at the start of a statement (to continue the line "
            "above, end it with the operator)\n    + b\n    ^\n");
  EXPECT_EQ(body_error("(x) = 1"),
            "t.t:2:1: error: unexpected '(' at the start of a statement\n  (x) = 1\n  ^\n");
  EXPECT_EQ(body_error("x = 1e999"),
            "t.t:2:5: error: number out of range\n  x = 1e999\n      ^~~~~\n");
  EXPECT_EQ(body_error("x = 3y"),
            "t.t:2:5: error: malformed number '3y'\n  x = 3y\n      ^~\n");
  EXPECT_EQ(body_error("x[s]: 1"),
            "t.t:2:1: error: 'x[s]' belongs to another system; give its value there as 'x: ...'\n"
            "  x[s]: 1\n  ^~~~\n");
}

TEST(SystemErrors, Declarations) {
  EXPECT_EQ(body_error("STATE"),
            "t.t:2:6: error: expected a name after 'STATE'\n  STATE\n       ^\n");
  EXPECT_EQ(body_error("state \" none"),
            "t.t:2:6: error: expected a name after 'state'\n  state \" none\n       ^\n");
  EXPECT_EQ(body_error("input u, v"),
            "t.t:2:8: error: unexpected ',' after the end of the statement\n  input u, v\n"
            "         ^\n");
  EXPECT_EQ(body_error("time t t2"),
            "t.t:2:8: error: 'TIME' declares exactly one name\n  time t t2\n         ^~\n");
  EXPECT_EQ(body_error("TSAMP a b"),
            "t.t:2:9: error: 'TSAMP' declares exactly one name\n  TSAMP a b\n          ^\n");
  EXPECT_EQ(body_error("INITIAL x"),
            "t.t:2:9: error: unexpected 'x' after the end of the statement\n  INITIAL x\n"
            "          ^\n");
}

TEST(SystemErrors, KeywordsAsNames) {
  EXPECT_EQ(body_error("new = 3"),
            "t.t:2:1: error: 'new' is a keyword and cannot name a variable\n  new = 3\n  ^~~\n");
  EXPECT_EQ(body_error("Time: 3"),
            "t.t:2:1: error: 'Time' is a keyword and cannot name a variable\n  Time: 3\n  ^~~~\n");
  EXPECT_EQ(body_error("if[s] = 3"),
            "t.t:2:1: error: 'if' is a keyword and cannot name a variable\n  if[s] = 3\n  ^~\n");
  EXPECT_EQ(body_error("x = new + 1"),
            "t.t:2:5: error: 'new' is a keyword and cannot name a variable\n  x = new + 1\n"
            "      ^~~\n");
  EXPECT_EQ(body_error("state x sort"),
            "t.t:2:9: error: 'sort' is a keyword and cannot name a variable\n  state x sort\n"
            "          ^~~~\n");
  EXPECT_EQ(body_error("input der"),
            "t.t:2:7: error: 'der' is a keyword and cannot name a variable\n  input der\n"
            "        ^~~\n");
  EXPECT_EQ(body_error("y = x[system]"),
            "t.t:2:7: error: 'system' is a keyword and cannot name a system\n  y = x[system]\n"
            "        ^~~~~~\n");
  // END followed by '=' is a misused keyword, not the end of the system.
  auto p = system_file("continuous system s\nend = 1\nx = 2\nend\n");
  EXPECT_EQ(p.errors,
            "t.t:2:1: error: 'end' is a keyword and cannot name a variable\n  end = 1\n  ^~~\n");
  EXPECT_TRUE(p.file.systems.empty());
}

TEST(SystemErrors, Headers) {
  EXPECT_EQ(system_errors("continuous system\nend\n"),
            "t.t:1:18: error: expected a system name after 'system'\n  continuous system\n"
            "                   ^\n");
  EXPECT_EQ(system_errors("CONTINUOUS proc\nEND\n"),
            "t.t:1:12: error: expected 'SYSTEM' after 'CONTINUOUS'\n  CONTINUOUS proc\n"
            "             ^~~~\n");
  EXPECT_EQ(system_errors("discrete system a b\nend\n"),
            "t.t:1:19: error: unexpected 'b' after the system name\n  discrete system a b\n"
            "                    ^\n");
  EXPECT_EQ(system_errors("connecting system input\nend\n"),
            "t.t:1:19: error: 'input' is a keyword and cannot name a system\n"
            "  connecting system input\n                    ^~~~~\n");
  EXPECT_EQ(system_errors("CONTINUOUS SYSTEM proc \" ok\nEND junk\n"),
            "t.t:2:5: error: unexpected 'junk' after 'END'\n  END junk\n      ^~~~\n");
}

TEST(SystemErrors, MisspeltHeaders) {
  // Reported at the word; the body is still parsed, so its errors come in
  // the same run, but the system is not kept.
  auto p = system_file("CONTINOUS SYSTEM kw\nx = (1\nend\ncontinuous system ok\ny = 1\nend\n");
  EXPECT_EQ(p.errors,
            "t.t:1:1: error: unknown system kind 'CONTINOUS' (did you mean CONTINUOUS?)\n"
            "  CONTINOUS SYSTEM kw\n  ^~~~~~~~~\n"
            "t.t:2:7: error: expected ')' to close '(' at column 5\n  x = (1\n        ^\n");
  EXPECT_EQ(dump(p.file), "continuous ok\n  y = 1\n");
  EXPECT_EQ(system_errors("Discete system d\nend\n"),
            "t.t:1:1: error: unknown system kind 'Discete' (did you mean DISCRETE?)\n"
            "  Discete system d\n  ^~~~~~~\n");
  EXPECT_EQ(system_errors("conecting system c\nend\n"),
            "t.t:1:1: error: unknown system kind 'conecting' (did you mean CONNECTING?)\n"
            "  conecting system c\n  ^~~~~~~~~\n");
  // Any word before SYSTEM; a near word without SYSTEM gets the rest checked.
  EXPECT_EQ(system_errors("CONT SYSTEM a\nEND\n"),
            "t.t:1:1: error: unknown system kind 'CONT' (a system is CONTINUOUS, DISCRETE or "
            "CONNECTING)\n  CONT SYSTEM a\n  ^~~~\n");
  EXPECT_EQ(system_errors("Continous kw\nend\n"),
            "t.t:1:1: error: unknown system kind 'Continous' (did you mean CONTINUOUS?)\n"
            "  Continous kw\n  ^~~~~~~~~\n");
  EXPECT_EQ(system_errors("CONTINOUS SYSTEM a b\nEND\n"),
            "t.t:1:1: error: unknown system kind 'CONTINOUS' (did you mean CONTINUOUS?)\n"
            "  CONTINOUS SYSTEM a b\n  ^~~~~~~~~\n"
            "t.t:1:20: error: unexpected 'b' after the system name\n  CONTINOUS SYSTEM a b\n"
            "                     ^\n");
  // Inside a system a misspelt header needs its SYSTEM; the END it lacks
  // names it as typed.
  p = system_file("continuous system a\nx = 1\ncontinous system b\ny = 2\n");
  EXPECT_EQ(p.errors,
            "t.t:3:1: error: 'END' expected (to close 'CONTINUOUS SYSTEM a' at line 1)\n"
            "  continous system b\n  ^\n"
            "t.t:3:1: error: unknown system kind 'continous' (did you mean CONTINUOUS?)\n"
            "  continous system b\n  ^~~~~~~~~\n"
            "t.t:4:6: error: 'END' expected (to close 'continous SYSTEM b' at line 3)\n"
            "  y = 2\n       ^\n");
  EXPECT_TRUE(p.file.systems.empty());
}

TEST(SystemErrors, MisspeltDeclarationsAndSections) {
  EXPECT_EQ(body_error("STATES x"),
            "t.t:2:1: error: unknown declaration 'STATES' (did you mean STATE?)\n  STATES x\n"
            "  ^~~~~~\n");
  EXPECT_EQ(body_error("INPUTT u, v"),
            "t.t:2:1: error: unknown declaration 'INPUTT' (did you mean INPUT?)\n  INPUTT u, v\n"
            "  ^~~~~~\n");
  EXPECT_EQ(body_error("outputs y1 y2"),
            "t.t:2:1: error: unknown declaration 'outputs' (did you mean OUTPUT?)\n"
            "  outputs y1 y2\n  ^~~~~~~\n");
  EXPECT_EQ(body_error("DERR dx"),
            "t.t:2:1: error: unknown declaration 'DERR' (did you mean DER?)\n  DERR dx\n"
            "  ^~~~\n");
  EXPECT_EQ(body_error("Tme t"),
            "t.t:2:1: error: unknown declaration 'Tme' (did you mean TIME?)\n  Tme t\n  ^~~\n");
  EXPECT_EQ(body_error("nw z"),
            "t.t:2:1: error: unknown declaration 'nw' (did you mean NEW?)\n  nw z\n  ^~\n");
  EXPECT_EQ(body_error("TSAMPLE"),
            "t.t:2:1: error: unknown declaration 'TSAMPLE' (did you mean TSAMP?)\n  TSAMPLE\n"
            "  ^~~~~~~\n");
  EXPECT_EQ(body_error("INITAL"),
            "t.t:2:1: error: unknown keyword 'INITAL' (did you mean INITIAL?)\n  INITAL\n"
            "  ^~~~~~\n");
  EXPECT_EQ(body_error("SORTD \" dynamics"),
            "t.t:2:1: error: unknown keyword 'SORTD' (did you mean SORT?)\n"
            "  SORTD \" dynamics\n  ^~~~~\n");
  // A word and names, near no keyword.
  EXPECT_EQ(body_error("PARAMETER k"),
            "t.t:2:1: error: unknown declaration 'PARAMETER' (a declaration is INPUT, OUTPUT, "
            "STATE, DER, NEW, TIME or TSAMP)\n  PARAMETER k\n  ^~~~~~~~~\n");
  // A declaration's names may go on after a trailing comma.
  EXPECT_EQ(body_error("STATS x,\n  y"),
            "t.t:2:1: error: unknown declaration 'STATS' (did you mean STATE?)\n  STATS x,\n"
            "  ^~~~~\n");
  // Assignments, and lines with more than names, keep their messages.
  EXPECT_EQ(body_error("states = 1"), "");
  EXPECT_EQ(body_error("STATES x = 1"),
            "t.t:2:8: error: expected '=' or ':' after 'STATES'\n  STATES x = 1\n         ^\n");
  EXPECT_EQ(body_error("DERR dx 2"),
            "t.t:2:6: error: expected '=' or ':' after 'DERR'\n  DERR dx 2\n       ^~\n");
  EXPECT_EQ(body_error("sorts"),
            "t.t:2:1: error: unknown keyword 'sorts' (did you mean SORT?)\n  sorts\n  ^~~~~\n");
  EXPECT_EQ(body_error("xyz"), "t.t:2:4: error: expected '=' or ':' after 'xyz'\n  xyz\n     ^\n");
}

TEST(SystemErrors, EveryMisspeltLineIsReportedAndENDDEndsTheSystem) {
  auto p = system_file(R"(CONTINUOUS SYSTEM kw
STATES x
DERR dx
INITAL
dx = -x
ENDD
discrete system d
y = 1
end
)");
  EXPECT_EQ(p.error_count, 4u);
  EXPECT_EQ(p.errors,
            "t.t:2:1: error: unknown declaration 'STATES' (did you mean STATE?)\n  STATES x\n"
            "  ^~~~~~\n"
            "t.t:3:1: error: unknown declaration 'DERR' (did you mean DER?)\n  DERR dx\n  ^~~~\n"
            "t.t:4:1: error: unknown keyword 'INITAL' (did you mean INITIAL?)\n  INITAL\n"
            "  ^~~~~~\n"
            "t.t:6:1: error: unknown keyword 'ENDD' (did you mean END?)\n  ENDD\n  ^~~~\n");
  EXPECT_EQ(dump(p.file), "discrete d\n  y = 1\n");
}

TEST(SystemErrors, OutsideSystems) {
  EXPECT_EQ(system_errors("x = 1\n"),
            "t.t:1:1: error: expected CONTINUOUS SYSTEM, DISCRETE SYSTEM or CONNECTING SYSTEM\n"
            "  x = 1\n  ^\n");
  // One error for a headerless body, then the next system parses.
  auto p = system_file("input u\nx = u\nend\n\ncontinuous system b\ny = 1\nend\nz = 2\n");
  EXPECT_EQ(p.errors,
            "t.t:1:1: error: expected CONTINUOUS SYSTEM, DISCRETE SYSTEM or CONNECTING SYSTEM\n"
            "  input u\n  ^~~~~\n"
            "t.t:8:1: error: expected CONTINUOUS SYSTEM, DISCRETE SYSTEM or CONNECTING SYSTEM\n"
            "  z = 2\n  ^\n");
  EXPECT_EQ(dump(p.file), "continuous b\n  y = 1\n");
}

TEST(SystemErrors, MissingEnd) {
  EXPECT_EQ(system_errors("\" a process\n\nCONTINUOUS SYSTEM proc\nx = 1\ny = 2 \" last\n\n\n"),
            "t.t:5:13: error: 'END' expected (to close 'CONTINUOUS SYSTEM proc' at line 3)\n"
            "  y = 2 \" last\n"
            "              ^\n");
  EXPECT_EQ(system_errors("discrete system d"),
            "t.t:1:18: error: 'END' expected (to close 'DISCRETE SYSTEM d' at line 1)\n"
            "  discrete system d\n                   ^\n");
  // A header inside a system: the first lacks its END, the second parses.
  auto p = system_file("continuous system a\nx = 1\ncontinuous system b\ny = 2\nend\n");
  EXPECT_EQ(p.errors,
            "t.t:3:1: error: 'END' expected (to close 'CONTINUOUS SYSTEM a' at line 1)\n"
            "  continuous system b\n  ^\n");
  EXPECT_EQ(dump(p.file), "continuous b\n  y = 2\n");
  // A name too long for the short-string buffer (found by the fuzzer: the
  // message once read the name after the system was freed).
  EXPECT_EQ(system_errors("connecting system a_rather_long_system_name\n"),
            "t.t:1:44: error: 'END' expected (to close 'CONNECTING SYSTEM "
            "a_rather_long_system_name' at line 1)\n"
            "  connecting system a_rather_long_system_name\n"
            "                                             ^\n");
}

TEST(SystemErrors, BadHeaderSkipsToItsEnd) {
  auto p = system_file(
      "continuous system\nx = = 1\ny = ) \nend\ncontinuous system ok\nz = 1\nend\n");
  EXPECT_EQ(p.errors,
            "t.t:1:18: error: expected a system name after 'system'\n  continuous system\n"
            "                   ^\n");
  EXPECT_EQ(dump(p.file), "continuous ok\n  z = 1\n");
}

TEST(SystemErrors, OneErrorPerBadLineAndGoodSystemsSurvive) {
  auto p = system_file(R"(continuous system good1
x = 1
end
continuous system bad
a = (1 +
b = 2
c = 3 3
d = * 4
e = 5
end
discrete system good2
y = 2
end
)");
  EXPECT_EQ(p.error_count, 3u);
  EXPECT_EQ(p.errors,
            "t.t:5:9: error: expected an expression after '+'\n  a = (1 +\n          ^\n"
            "t.t:7:7: error: unexpected '3' after the end of the statement\n  c = 3 3\n"
            "        ^\n"
            "t.t:8:5: error: expected an expression after '='\n  d = * 4\n      ^\n");
  EXPECT_EQ(dump(p.file), "continuous good1\n  x = 1\ndiscrete good2\n  y = 2\n");
}

TEST(SystemErrors, LineNumbersWithEveryLineEnding) {
  for (const char* eol : {"\n", "\r\n", "\r"}) {
    const std::string text = std::string("continuous system s") + eol + "x = 1" + eol + eol +
                             "y = (2" + eol + "end" + eol;
    EXPECT_EQ(system_errors(text),
              "t.t:4:7: error: expected ')' to close '(' at column 5\n  y = (2\n        ^\n")
        << "line end " << (eol[0] == '\r' ? (eol[1] ? "CRLF" : "CR") : "LF");
  }
}

TEST(SystemErrors, BinaryBytes) {
  EXPECT_EQ(body_error(std::string("x = \x01")),
            "t.t:2:5: error: unexpected character '\\x01'\n  x =  \n      ^\n");
  EXPECT_EQ(body_error("\xce\xb8 = 1"),
            "t.t:2:1: error: unexpected character '\\xce'\n  \xce\xb8 = 1\n  ^\n");
  EXPECT_EQ(body_error("x = a \x1b[0m"),
            "t.t:2:7: error: unexpected character '\\x1b'\n  x = a  [0m\n        ^\n");
  EXPECT_EQ(system_errors(std::string("\0\0\0", 3)),
            "t.t:1:1: error: unexpected character '\\x00'\n     \n  ^\n");
  // Bytes inside comments are fine.
  EXPECT_EQ(body_error("x = 1 \" \x01\xff theta \xce\xb8"), "");
  // Every byte value, anywhere: no crash, only diagnostics.
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  for (int shift = 0; shift < 16; ++shift) {
    std::string text =
        "continuous system s\n" + all.substr(shift * 16) + all.substr(0, shift * 16) + "\nend\n";
    Diagnostics d;
    parse_system_file(testing::source(text), d);
    EXPECT_TRUE(d.has_errors());
  }
}

}  // namespace
}  // namespace clyde
