// Command lines: verbs, the three kinds of argument, places, comments, line
// endings, and the wording of command errors.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::printed;
using testing::source;
using testing::tree;
using Kind = ast::CommandArg::Kind;

using testing::Commands;
using testing::commands;

// "verb | word(a) quoted(b) name=tree ..." for one command.
std::string show(const ast::Command& c) {
  std::string s = c.verb.text;
  for (const ast::CommandArg& a : c.args) {
    switch (a.kind) {
      case Kind::Word: s += " word(" + a.text + ")"; break;
      case Kind::Quoted: s += " quoted(" + a.text + ")"; break;
      case Kind::Assignment:
        s += " " + a.target->name.text +
             (a.target->system ? "[" + a.target->system->text + "]" : "") + "=" + tree(*a.value);
        break;
    }
  }
  return s;
}

std::string one(const std::string& line) {
  Commands c = commands(line);
  if (!c.errors.empty()) return c.errors;
  if (c.file.commands.size() != 1) return "not one command";
  return show(c.file.commands[0]);
}

TEST(Commands, ThesisAndManualExamples) {
  EXPECT_EQ(one("syst threelinksys mqvalue consys"),
            "syst word(threelinksys) word(mqvalue) word(consys)");
  EXPECT_EQ(one("par m3: 0.001"), "par m3=0.001");
  EXPECT_EQ(one("par k[pi]: 2"), "par k[pi]=2");
  EXPECT_EQ(one("init theta2: -1.55"), "init theta2=(- 1.55)");
  EXPECT_EQ(one("simu 0 10 0.01"), "simu word(0) word(10) word(0.01)");
  EXPECT_EQ(one("store theta1 theta2 theta3"), "store word(theta1) word(theta2) word(theta3)");
  EXPECT_EQ(one("export 'out dir/a.csv' t x"), "export quoted(out dir/a.csv) word(t) word(x)");
  EXPECT_EQ(one("text 'Fig 3.5'"), "text quoted(Fig 3.5)");
  EXPECT_EQ(one("plot x2(x1)"), "plot word(x2(x1))");
  EXPECT_EQ(one("axes h 0 10 v -4 1"),
            "axes word(h) word(0) word(10) word(v) word(-4) word(1)");
  EXPECT_EQ(one("macro fig3_6 a b"), "macro word(fig3_6) word(a) word(b)");
  EXPECT_EQ(one("end"), "end");
  EXPECT_EQ(one("SIMU"), "SIMU");
  EXPECT_EQ(one("simu cont 20"), "simu word(cont) word(20)");
  EXPECT_EQ(one("hcopy fig3_5.svg"), "hcopy word(fig3_5.svg)");
  EXPECT_EQ(one("error 1e-8"), "error word(1e-8)");
  EXPECT_EQ(one("for i = 1 to 4"), "for word(i) word(=) word(1) word(to) word(4)");
}

TEST(Commands, Words) {
  EXPECT_EQ(one("hcopy out/fig 3.csv"), "hcopy word(out/fig) word(3.csv)");
  EXPECT_EQ(one("plot theta1[mqvalue]"), "plot word(theta1[mqvalue])");
  EXPECT_EQ(one("simu 0 2*pi"), "simu word(0) word(2*pi)");
  EXPECT_EQ(one("disp -1.55 +x ( a,b"), "disp word(-1.55) word(+x) word(() word(a,b)");
  // Blanks within parentheses that close belong to the word.
  EXPECT_EQ(one("simu 0 (1 + 1) 0.5"), "simu word(0) word((1 + 1)) word(0.5)");
  EXPECT_EQ(one("syst b=springbeam(2, a) x"), "syst word(b=springbeam(2, a)) word(x)");
  EXPECT_EQ(one("plot x(t) y( t )"), "plot word(x(t)) word(y( t ))");
  EXPECT_EQ(one("get f\xc3\xa9.par"), "get word(f\xc3\xa9.par)");  // UTF-8 file names
  EXPECT_EQ(one("plot x[ y"), "plot word(x[) word(y)");
}

TEST(Commands, Quoted) {
  EXPECT_EQ(one("text 'it''s'"), "text quoted(it's)");
  EXPECT_EQ(one("text ''"), "text quoted()");
  EXPECT_EQ(one("text ''''"), "text quoted(')");
  EXPECT_EQ(one("text 'say \"hi\"' x"), "text quoted(say \"hi\") word(x)");
  EXPECT_EQ(one("text '\tθ'"), "text quoted(\tθ)");
}

TEST(Commands, Assignments) {
  EXPECT_EQ(one("par m3:0.1"), "par m3=0.1");
  EXPECT_EQ(one("par m3 : 0.1"), "par m3=0.1");
  EXPECT_EQ(one("par m3 :0.1"), "par m3=0.1");
  EXPECT_EQ(one("par a: 1 b: 2*x"), "par a=1 b=(* 2 x)");
  EXPECT_EQ(one("par a: 1 -2 b: 3"), "par a=(- 1 2) b=3");  // as far as an expression goes
  EXPECT_EQ(one("par a: sin(pi/2) c"), "par a=(sin() (/ pi 2)) word(c)");
  EXPECT_EQ(one("init theta1[ThreeLinkSys]: -pi/2"), "init theta1[ThreeLinkSys]=(/ (- pi) 2)");
  EXPECT_EQ(one("par k: IF t > 1 THEN 2 ELSE 3"), "par k=(if (> t 1) 2 3)");
  EXPECT_EQ(one("par a: 1 'q' w"), "par a=1 quoted(q) word(w)");
  EXPECT_EQ(one("par Gain: 2"), "par Gain=2");
}

TEST(Commands, Places) {
  //                           0         1         2         3
  //                           0123456789012345678901234567890123456
  Commands c = commands("  par  m3: 0.001 'a b'  w   \" comment\n");
  ASSERT_EQ(c.errors, "");
  ASSERT_EQ(c.file.commands.size(), 1u);
  const ast::Command& cmd = c.file.commands[0];
  EXPECT_EQ(cmd.verb.text, "par");
  EXPECT_EQ(cmd.verb.key, "par");
  EXPECT_EQ(cmd.offset, 2u);
  EXPECT_EQ(cmd.verb.offset, 2u);
  EXPECT_EQ(cmd.rest_offset, 5u);
  EXPECT_EQ(cmd.end, 25u);
  ASSERT_EQ(cmd.args.size(), 3u);
  EXPECT_EQ(cmd.args[0].kind, Kind::Assignment);
  EXPECT_EQ(cmd.args[0].offset, 7u);
  EXPECT_EQ(cmd.args[0].end, 16u);
  EXPECT_EQ(cmd.args[0].text, "m3: 0.001");
  EXPECT_EQ(cmd.args[0].target->name.offset, 7u);
  EXPECT_EQ(cmd.args[0].value->offset, 11u);
  EXPECT_EQ(cmd.args[0].value->end, 16u);
  EXPECT_EQ(cmd.args[1].kind, Kind::Quoted);
  EXPECT_EQ(cmd.args[1].offset, 17u);
  EXPECT_EQ(cmd.args[1].end, 22u);
  EXPECT_EQ(cmd.args[2].kind, Kind::Word);
  EXPECT_EQ(cmd.args[2].offset, 24u);
  EXPECT_EQ(cmd.args[2].end, 25u);
}

TEST(Commands, RestOffsetAndEndWithoutArguments) {
  Commands c = commands("simu\nsimu   \" again\n");
  ASSERT_EQ(c.file.commands.size(), 2u);
  EXPECT_EQ(c.file.commands[0].rest_offset, 4u);
  EXPECT_EQ(c.file.commands[0].end, 4u);
  EXPECT_EQ(c.file.commands[1].offset, 5u);
  EXPECT_EQ(c.file.commands[1].rest_offset, 9u);
  EXPECT_EQ(c.file.commands[1].end, 9u);
}

TEST(Commands, FilesLinesAndComments) {
  const std::string text =
      "\" a macro file\n\nsyst a b   \" load\n   \n\t\" indented comment\nsimu 0 1\nend";
  std::string crlf, cr;
  for (char ch : text) {
    crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    cr += ch == '\n' ? '\r' : ch;
  }
  for (const std::string& t : {text, crlf, cr}) {
    Commands c = commands(t);
    EXPECT_EQ(c.errors, "");
    ASSERT_EQ(c.file.commands.size(), 3u);
    EXPECT_EQ(show(c.file.commands[0]), "syst word(a) word(b)");
    EXPECT_EQ(show(c.file.commands[1]), "simu word(0) word(1)");
    EXPECT_EQ(show(c.file.commands[2]), "end");
  }
  EXPECT_TRUE(commands("").file.commands.empty());
  EXPECT_TRUE(commands("\n \" x\n").file.commands.empty());
}

TEST(CommandErrors, Pinned) {
  EXPECT_EQ(one("par m3:"),
            "cmd:1:8: error: expected a value after 'm3:'\n  par m3:\n         ^\n");
  EXPECT_EQ(one("par m3 :  \" none"),
            "cmd:1:9: error: expected a value after 'm3:'\n  par m3 :  \" none\n          ^\n");
  EXPECT_EQ(one("par k[pi]: )"),
            "cmd:1:12: error: expected a value after 'k[pi]:'\n  par k[pi]: )\n             ^\n");
  EXPECT_EQ(one("par x: (1+"),
            "cmd:1:11: error: expected an expression after '+'\n  par x: (1+\n            ^\n");
  EXPECT_EQ(one("par x: (1"),
            "cmd:1:10: error: expected ')' to close '(' at column 8\n  par x: (1\n           ^\n");
  EXPECT_EQ(one("par x: 1e999"),
            "cmd:1:8: error: number out of range\n  par x: 1e999\n         ^~~~~\n");
  EXPECT_EQ(one("par a: 1,2"),
            "cmd:1:9: error: arguments must be separated by blanks\n  par a: 1,2\n          ^\n");
  EXPECT_EQ(one("text 'abc"),
            "cmd:1:6: error: unterminated string (missing ')\n  text 'abc\n       ^\n");
  EXPECT_EQ(one("text 'a'b"),
            "cmd:1:9: error: arguments must be separated by blanks\n  text 'a'b\n          ^\n");
  EXPECT_EQ(one("text a'b'"),
            "cmd:1:7: error: arguments must be separated by blanks\n  text a'b'\n        ^\n");
  EXPECT_EQ(one("plot(x)"),
            "cmd:1:5: error: arguments must be separated by blanks\n  plot(x)\n      ^\n");
  EXPECT_EQ(one("3 x"), "cmd:1:1: error: expected a command name, found '3'\n  3 x\n  ^\n");
  EXPECT_EQ(one("'x'"), "cmd:1:1: error: expected a command name, found '''\n  'x'\n  ^\n");
  EXPECT_EQ(one("par new: 3"),
            "cmd:1:5: error: 'new' is a keyword and cannot name a variable\n  par new: 3\n"
            "      ^~~\n");
  EXPECT_EQ(one(std::string("simu \x01")),
            "cmd:1:6: error: unexpected character '\\x01'\n  simu  \n       ^\n");
  EXPECT_EQ(one(std::string("text 'a\x02'")),
            "cmd:1:8: error: unexpected character '\\x02'\n  text 'a '\n         ^\n");
  EXPECT_EQ(one("\xce\xb8 1"), "cmd:1:1: error: unexpected character '\\xce'\n  \xce\xb8 1\n  ^\n");
}

TEST(CommandErrors, EachBadLineReportedOthersKept) {
  Commands c = commands("syst a\npar m3:\r\ntext 'x\rsimu 0 1\n3\n");
  EXPECT_EQ(c.errors,
            "cmd:2:8: error: expected a value after 'm3:'\n  par m3:\n         ^\n"
            "cmd:3:6: error: unterminated string (missing ')\n  text 'x\n       ^\n"
            "cmd:5:1: error: expected a command name, found '3'\n  3\n  ^\n");
  ASSERT_EQ(c.file.commands.size(), 2u);
  EXPECT_EQ(show(c.file.commands[1]), "simu word(0) word(1)");
}

TEST(CommandErrors, EveryByteValue) {
  for (int b = 0; b < 256; ++b) {
    const std::string line = std::string("plot a") + static_cast<char>(b) + "b 'c" +
                             static_cast<char>(b) + "' d: " + static_cast<char>(b);
    Diagnostics d;
    parse_command_file(source(line), d);  // no crash; errors or not
  }
}

}  // namespace
}  // namespace clyde
