// The commands with a syntax of their own (FOR, NEXT, IF, GOTO, LABEL, LET,
// WRITE): their forms, places, keywords in any case, keywords inside names,
// and every message for a malformed one.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::cat;
using testing::printed;
using testing::source;
using testing::tree;

using Parsed = testing::Commands;
using testing::commands;

// The form of a command in one line: "for i = 1 to (* n 2) step 0.5".
std::string show_form(const ast::Command& c) {
  struct Printer {
    std::string operator()(const std::monostate&) const { return "none"; }
    std::string operator()(const ast::For& f) const {
      std::string s = cat("for ", f.var.text, " = ", tree(*f.first), " to ", tree(*f.last));
      if (f.step) s += cat(" step ", tree(*f.step));
      return s;
    }
    std::string operator()(const ast::Next& n) const {
      return n.var ? cat("next ", n.var->text) : std::string("next");
    }
    std::string operator()(const ast::IfGoto& i) const {
      return cat("if ", tree(*i.condition), " goto ", i.label.text);
    }
    std::string operator()(const ast::Goto& g) const { return cat("goto ", g.label.text); }
    std::string operator()(const ast::Label& l) const { return cat("label ", l.name.text); }
    std::string operator()(const ast::Let& l) const {
      return cat("let ", l.var.text, " = ", tree(*l.value));
    }
    std::string operator()(const ast::Write& w) const {
      std::string s = "write";
      for (const ast::WriteItem& item : w.items) {
        switch (item.kind) {
          case ast::WriteItem::Kind::Text: s += cat(" text(", item.text, ")"); break;
          case ast::WriteItem::Kind::Expression:
            s += cat(" expr(", tree(*item.value), ")");
            break;
          case ast::WriteItem::Kind::Word: s += cat(" word(", item.text, ")"); break;
        }
      }
      return s;
    }
  };
  return std::visit(Printer{}, c.form);
}

// The form of one line, or its printed errors.
std::string form(const std::string& line) {
  Parsed p = commands(line);
  if (!p.errors.empty()) return p.errors;
  if (p.file.commands.size() != 1) return "not one command";
  return show_form(p.file.commands[0]);
}

// The first line of the printed error: "cmd:1:5: error: message".
std::string error(const std::string& line) {
  Parsed p = commands(line);
  if (p.errors.empty()) return "no error";
  return p.errors.substr(0, p.errors.find('\n'));
}

template <typename T>
const T& form_of(const Parsed& p, size_t i = 0) {
  return std::get<T>(p.file.commands.at(i).form);
}

// ---- FOR -----------------------------------------------------------------

TEST(ForForm, Accepted) {
  EXPECT_EQ(form("for i = 1 to 4"), "for i = 1 to 4");
  EXPECT_EQ(form("for i = 1 to n*2 step 0.5"), "for i = 1 to (* n 2) step 0.5");
  EXPECT_EQ(form("for x=0 to 1 step -0.1"), "for x = 0 to 1 step (- 0.1)");
  EXPECT_EQ(form("for k = n-1 to 0 step -1"), "for k = (- n 1) to 0 step (- 1)");
  EXPECT_EQ(form("for i = if a > 1 then 1 else 2 to sin(t)"),
            "for i = (if (> a 1) 1 2) to (sin() t)");
  EXPECT_EQ(form("for i = (1)to(3)step(2)"), "for i = 1 to 3 step 2");
}

TEST(ForForm, KeywordsInAnyCase) {
  EXPECT_EQ(form("FOR I = 1 TO 4 STEP 2"), "for I = 1 to 4 step 2");
  EXPECT_EQ(form("For i = 1 To 4 StEp 2"), "for i = 1 to 4 step 2");
}

// TO and STEP end an expression only as whole words at its top level.
TEST(ForForm, NamesContainingTheKeywords) {
  EXPECT_EQ(form("for top = stepper to top*2 step tomato"),
            "for top = stepper to (* top 2) step tomato");
  EXPECT_EQ(form("for i = f(to, step) to max(to, 3)"),
            "for i = (f() to step) to (max() to 3)");
  EXPECT_EQ(form("for to = to to to step step"), "for to = to to to step step");
  EXPECT_EQ(form("for i = x[to] to y[step]"), "for i = x[to] to y[step]");
}

TEST(ForForm, Places) {
  //                      0         1         2
  //                      0123456789012345678901234
  Parsed p = commands("for i = 1 to n*2 step 0.5");
  ASSERT_EQ(p.errors, "");
  const ast::For& f = form_of<ast::For>(p);
  EXPECT_EQ(f.var.offset, 4u);
  EXPECT_EQ(f.var.key, "i");
  EXPECT_EQ(f.first->offset, 8u);
  EXPECT_EQ(f.first->end, 9u);
  EXPECT_EQ(f.to_offset, 10u);
  EXPECT_EQ(f.last->offset, 13u);
  EXPECT_EQ(f.last->end, 16u);
  EXPECT_EQ(f.step_offset, 17u);
  EXPECT_EQ(f.step->offset, 22u);
  EXPECT_EQ(f.step->end, 25u);
  Parsed q = commands("  FOR Big = 1 TO 2  \" count");
  ASSERT_EQ(q.errors, "");
  const ast::For& g = form_of<ast::For>(q);
  EXPECT_EQ(g.var.text, "Big");
  EXPECT_EQ(g.var.key, "big");
  EXPECT_EQ(g.var.offset, 6u);
  EXPECT_EQ(g.to_offset, 14u);
  EXPECT_EQ(g.last->end, 18u);
  EXPECT_FALSE(g.step);
}

TEST(ForForm, Errors) {
  EXPECT_EQ(commands("for").errors,
            "cmd:1:4: error: expected FOR name = first TO last [STEP step]\n  for\n     ^\n");
  EXPECT_EQ(error("for 3 = 1 to 2"),
            "cmd:1:5: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i 1 to 3"), "cmd:1:7: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i = 1 3"), "cmd:1:11: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i = 1 too 3"),
            "cmd:1:11: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(commands("for i = 1 to 3 4").errors,
            "cmd:1:16: error: expected FOR name = first TO last [STEP step]\n"
            "  for i = 1 to 3 4\n                 ^\n");
  EXPECT_EQ(error("for i = 1 to 3 stepp 2"),
            "cmd:1:16: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i = 1 to 3 step 1 2"),
            "cmd:1:23: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i ="), "cmd:1:8: error: expected an expression after '='");
  EXPECT_EQ(error("for i = to 3"), "cmd:1:12: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(error("for i = 1 TO"), "cmd:1:13: error: expected an expression after 'TO'");
  EXPECT_EQ(error("for i = 1 to 2 step"), "cmd:1:20: error: expected an expression after 'step'");
  EXPECT_EQ(error("for i = (1 to 2"), "cmd:1:12: error: expected ')' to close '(' at column 9");
  EXPECT_EQ(error("for i = 1 + * 2 to 3"), "cmd:1:13: error: expected an expression after '+'");
  // After an operator `to` is an operand, a name like any other.
  EXPECT_EQ(error("for i = 1+ to 2"), "cmd:1:15: error: expected FOR name = first TO last [STEP step]");
  EXPECT_EQ(commands("for end = 1 to 2").errors,
            "cmd:1:5: error: 'end' is a keyword and cannot name a variable\n"
            "  for end = 1 to 2\n      ^~~\n");
  EXPECT_EQ(error("for If = 1 to 2"), "cmd:1:5: error: 'If' is a keyword and cannot name a variable");
  EXPECT_EQ(error("for i = 1 to state"),
            "cmd:1:14: error: 'state' is a keyword and cannot name a variable");
}

// ---- NEXT ----------------------------------------------------------------

TEST(NextForm, AcceptedAndPlaces) {
  EXPECT_EQ(form("next"), "next");
  EXPECT_EQ(form("next i"), "next i");
  EXPECT_EQ(form("NEXT Step"), "next Step");
  Parsed p = commands("next   I");
  ASSERT_EQ(p.errors, "");
  const ast::Next& n = form_of<ast::Next>(p);
  ASSERT_TRUE(n.var);
  EXPECT_EQ(n.var->offset, 7u);
  EXPECT_EQ(n.var->key, "i");
}

TEST(NextForm, Errors) {
  EXPECT_EQ(commands("next i j").errors,
            "cmd:1:8: error: expected NEXT [name]\n  next i j\n         ^\n");
  EXPECT_EQ(error("next 3"), "cmd:1:6: error: expected NEXT [name]");
  EXPECT_EQ(error("next i+1"), "cmd:1:7: error: expected NEXT [name]");
  EXPECT_EQ(error("next sort"), "cmd:1:6: error: 'sort' is a keyword and cannot name a variable");
}

// ---- IF ... GOTO ---------------------------------------------------------

TEST(IfGotoForm, Accepted) {
  EXPECT_EQ(form("if s < 100 goto twice"), "if (< s 100) goto twice");
  EXPECT_EQ(form("IF x AND NOT y GOTO Done"), "if (and x (not y)) goto Done");
  EXPECT_EQ(form("if (a)goto b"), "if a goto b");
  EXPECT_EQ(form("if gotox > goto1 goto gotoy"), "if (> gotox goto1) goto gotoy");
  EXPECT_EQ(form("if if a then 0 else 1 goto end"), "if (if a 0 1) goto end");
}

TEST(IfGotoForm, Places) {
  //                      0         1         2
  //                      012345678901234567890
  Parsed p = commands("if s < 100 GoTo twice");
  ASSERT_EQ(p.errors, "");
  const ast::IfGoto& i = form_of<ast::IfGoto>(p);
  EXPECT_EQ(i.condition->offset, 3u);
  EXPECT_EQ(i.condition->end, 10u);
  EXPECT_EQ(i.goto_offset, 11u);
  EXPECT_EQ(i.label.offset, 16u);
  EXPECT_EQ(i.label.key, "twice");
}

TEST(IfGotoForm, Errors) {
  EXPECT_EQ(commands("if").errors,
            "cmd:1:3: error: expected a condition after 'if'\n  if\n    ^\n");
  EXPECT_EQ(commands("if x > 1").errors,
            "cmd:1:9: error: expected 'GOTO label' after the condition of IF\n"
            "  if x > 1\n          ^\n");
  EXPECT_EQ(error("if x y goto a"),
            "cmd:1:6: error: expected 'GOTO label' after the condition of IF");
  EXPECT_EQ(error("if x > 1 goto"), "cmd:1:14: error: expected a label after GOTO");
  EXPECT_EQ(error("if x goto 3"), "cmd:1:11: error: expected a label after GOTO");
  EXPECT_EQ(commands("if x goto a b").errors,
            "cmd:1:13: error: unexpected 'b' after the label\n  if x goto a b\n              ^\n");
  EXPECT_EQ(error("if x > * 1 goto a"), "cmd:1:8: error: expected an expression after '>'");
  EXPECT_EQ(error("if x > goto a"),  // an operand named goto
            "cmd:1:13: error: expected 'GOTO label' after the condition of IF");
  EXPECT_EQ(error("if end goto a"), "cmd:1:4: error: 'end' is a keyword and cannot name a variable");
}

// ---- GOTO and LABEL ------------------------------------------------------

TEST(GotoAndLabelForms, AcceptedAndPlaces) {
  EXPECT_EQ(form("goto again"), "goto again");
  EXPECT_EQ(form("GOTO End"), "goto End");
  EXPECT_EQ(form("label again"), "label again");
  EXPECT_EQ(form("LABEL sort"), "label sort");
  Parsed p = commands("goto  Loop2\nlabel\tLoop2");
  ASSERT_EQ(p.errors, "");
  EXPECT_EQ(form_of<ast::Goto>(p, 0).label.offset, 6u);
  EXPECT_EQ(form_of<ast::Goto>(p, 0).label.key, "loop2");
  EXPECT_EQ(form_of<ast::Label>(p, 1).name.offset, 18u);
  EXPECT_EQ(form_of<ast::Label>(p, 1).name.text, "Loop2");
}

TEST(GotoAndLabelForms, Errors) {
  EXPECT_EQ(commands("goto").errors, "cmd:1:5: error: GOTO takes one label\n  goto\n      ^\n");
  EXPECT_EQ(error("goto a b"), "cmd:1:8: error: GOTO takes one label");
  EXPECT_EQ(error("goto 3"), "cmd:1:6: error: GOTO takes one label");
  EXPECT_EQ(commands("label").errors, "cmd:1:6: error: LABEL takes one name\n  label\n       ^\n");
  EXPECT_EQ(error("label a b"), "cmd:1:9: error: LABEL takes one name");
  EXPECT_EQ(error("label a-b"), "cmd:1:8: error: LABEL takes one name");
  EXPECT_EQ(error("label 'a'"), "cmd:1:7: error: LABEL takes one name");
}

// ---- LET -----------------------------------------------------------------

TEST(LetForm, AcceptedAndPlaces) {
  EXPECT_EQ(form("let s = s + i"), "let s = (+ s i)");
  EXPECT_EQ(form("LET X=2*pi"), "let X = (* 2 pi)");
  EXPECT_EQ(form("let total = if n > 1 then n else 1"), "let total = (if (> n 1) n 1)");
  EXPECT_EQ(form("let steps = tops"), "let steps = tops");
  //                      0         1
  //                      0123456789012345
  Parsed p = commands("let Gain = k[pd]");
  ASSERT_EQ(p.errors, "");
  const ast::Let& l = form_of<ast::Let>(p);
  EXPECT_EQ(l.var.offset, 4u);
  EXPECT_EQ(l.var.key, "gain");
  EXPECT_EQ(l.value->offset, 11u);
  EXPECT_EQ(l.value->end, 16u);
}

TEST(LetForm, Errors) {
  EXPECT_EQ(commands("let").errors,
            "cmd:1:4: error: expected LET name = expression\n  let\n     ^\n");
  EXPECT_EQ(error("let = 3"), "cmd:1:5: error: expected LET name = expression");
  EXPECT_EQ(error("let x 3"), "cmd:1:7: error: expected LET name = expression");
  EXPECT_EQ(error("let x: 3"), "cmd:1:6: error: expected LET name = expression");
  EXPECT_EQ(error("let x[s] = 1"), "cmd:1:6: error: expected LET name = expression");
  EXPECT_EQ(error("let x ="), "cmd:1:8: error: expected an expression after '='");
  EXPECT_EQ(commands("let x = 1 2").errors,
            "cmd:1:11: error: unexpected '2' after the expression\n  let x = 1 2\n            ^\n");
  EXPECT_EQ(error("let x = a = b"), "cmd:1:11: error: unexpected '=' after the expression");
  EXPECT_EQ(error("let then = 1"), "cmd:1:5: error: 'then' is a keyword and cannot name a variable");
  EXPECT_EQ(error("let x = 1e999"), "cmd:1:9: error: number out of range");
}

// ---- WRITE ---------------------------------------------------------------

TEST(WriteForm, Items) {
  EXPECT_EQ(form("write"), "write");
  EXPECT_EQ(form("write 'x =' x out/x.csv 2*pi run$i 1.csv ${n}"),
            "write text(x =) expr(x) word(out/x.csv) expr((* 2 pi)) word(run$i) word(1.csv) "
            "word(${n})");
  EXPECT_EQ(form("WRITE 'it''s' (1 sin(x)"), "write text(it's) word((1) expr((sin() x))");
  EXPECT_EQ(form("write x[sys] 1e999 end"), "write expr(x[sys]) word(1e999) word(end)");
}

TEST(WriteForm, Places) {
  //                      0         1
  //                      0123456789012345678
  Parsed p = commands("write 'a b' x+1 f/g");
  ASSERT_EQ(p.errors, "");
  const ast::Write& w = form_of<ast::Write>(p);
  ASSERT_EQ(w.items.size(), 3u);
  EXPECT_EQ(w.items[0].offset, 6u);
  EXPECT_EQ(w.items[0].end, 11u);
  EXPECT_EQ(w.items[1].offset, 12u);
  EXPECT_EQ(w.items[1].end, 15u);
  EXPECT_EQ(w.items[1].text, "x+1");
  EXPECT_EQ(w.items[1].value->offset, 12u);
  EXPECT_EQ(w.items[1].value->end, 15u);
  EXPECT_EQ(w.items[2].offset, 16u);
  EXPECT_EQ(w.items[2].end, 19u);
}

TEST(WriteForm, Errors) {
  EXPECT_EQ(commands("write a: 1").errors,
            "cmd:1:7: error: unexpected assignment here\n  write a: 1\n        ^~~~\n");
}

// Bytes outside ASCII may stand in words (file names), never in a form.
TEST(CommandForms, NonAsciiBytes) {
  EXPECT_EQ(commands("let x = \xc3\xa9").errors,
            "cmd:1:9: error: unexpected character '\\xc3'\n  let x = \xc3\xa9\n          ^\n");
  EXPECT_EQ(error("for i = 1 to 2 \xce\xb8"), "cmd:1:16: error: unexpected character '\\xce'");
  EXPECT_EQ(error("goto \xce\xb8"), "cmd:1:6: error: unexpected character '\\xce'");
  EXPECT_EQ(form("write f\xc3\xa9.csv"), "write word(f\xc3\xa9.csv)");
}

// ---- the forms among other commands ----------------------------------------

TEST(CommandForms, OtherCommandsHaveNone) {
  EXPECT_EQ(form("simu 0 10"), "none");
  EXPECT_EQ(form("par m3: 0.1"), "none");
  EXPECT_EQ(form("macro count n"), "none");
  EXPECT_EQ(form("fork i = 1 to 3"), "none");
  EXPECT_EQ(form("end"), "none");
}

TEST(CommandForms, ArgumentsAreKept) {
  Parsed p = commands("for i = 1 to 4");
  ASSERT_EQ(p.file.commands.size(), 1u);
  const ast::Command& c = p.file.commands[0];
  ASSERT_EQ(c.args.size(), 5u);
  EXPECT_EQ(c.args[4].text, "4");
  EXPECT_EQ(c.rest_offset, 3u);
  EXPECT_EQ(c.end, 14u);
}

// Macro bodies are command lines of the same file, so their forms are
// parsed with the file.
TEST(CommandForms, InAMacroFile) {
  Parsed p = commands(
      "MACRO count n\nlet s = 0\nfor i = 1 to n\nlet s = s + i\nnext i\n"
      "label twice\nlet s = 2*s\nif s < 100 goto twice\nwrite s\nEND\n");
  ASSERT_EQ(p.errors, "");
  std::string all;
  for (const ast::Command& c : p.file.commands) all += show_form(c) + "\n";
  EXPECT_EQ(all,
            "none\nlet s = 0\nfor i = 1 to n\nlet s = (+ s i)\nnext i\nlabel twice\n"
            "let s = (* 2 s)\nif (< s 100) goto twice\nwrite expr(s)\nnone\n");
}

TEST(CommandForms, EachMalformedLineReportedOthersKept) {
  Parsed p = commands("macro m\nfor i = 1\nwrite i\nif i goto\nnext i\nlet = 1\nend\n");
  EXPECT_EQ(p.errors,
            "cmd:2:10: error: expected FOR name = first TO last [STEP step]\n  for i = 1\n"
            "           ^\n"
            "cmd:4:10: error: expected a label after GOTO\n  if i goto\n           ^\n"
            "cmd:6:5: error: expected LET name = expression\n  let = 1\n      ^\n");
  ASSERT_EQ(p.file.commands.size(), 4u);
  EXPECT_EQ(show_form(p.file.commands[1]), "write expr(i)");
  EXPECT_EQ(show_form(p.file.commands[2]), "next i");
}

}  // namespace
}  // namespace clyde
