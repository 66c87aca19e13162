// The argument forms parsed when a command runs: x[sys], y(x), block specs
// and `$` templates, with their places and every message.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include "lang/argument_forms.hpp"
#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::cat;
using testing::printed;
using testing::source;

std::string show(const ast::Ref& r) {
  return r.system ? cat(r.name.text, "[", r.system->text, "]") : r.name.text;
}

// Parses the whole text with `parse` and shows the result with `print`, or
// gives the printed errors.
template <typename Parse, typename Print>
std::string run(const std::string& text, Parse parse, Print print) {
  auto src = source(text, "arg");
  Diagnostics d;
  auto r = parse(src, 0, static_cast<uint32_t>(text.size()), d);
  if (!r) return d.empty() ? "failed without an error" : printed(d);
  if (!d.empty()) return "result with errors";
  return print(*r);
}

std::string reference(const std::string& text) {
  return run(text, parse_reference, [](const ast::Ref& r) { return show(r); });
}

std::string plot_item(const std::string& text) {
  return run(text, parse_plot_item, [](const ast::PlotItem& p) {
    return p.x ? cat(show(p.y), " against ", show(*p.x)) : show(p.y);
  });
}

std::string block_spec(const std::string& text) {
  return run(text, parse_block_spec, [](const ast::BlockSpec& b) {
    std::string s = b.alias ? cat(b.alias->text, " = ") : std::string();
    if (b.kind == ast::BlockSpec::Kind::File) return cat(s, "file ", b.file.text);
    s += cat("block ", b.type.text, b.parenthesised ? "()" : "");
    for (const ast::Text& a : b.args) s += cat(" <", a.text, ">");
    return s;
  });
}

std::string word_template(const std::string& text) {
  return run(text, parse_word_template, [](const ast::WordTemplate& t) {
    std::string s;
    for (const ast::TemplatePiece& p : t.pieces)
      s += p.kind == ast::TemplatePiece::Kind::Text ? cat("<", p.text, ">") : cat("$", p.name.text);
    return s;
  });
}

// The first line of the printed errors.
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// ---- references ----------------------------------------------------------

TEST(Reference, Accepted) {
  EXPECT_EQ(reference("theta1"), "theta1");
  EXPECT_EQ(reference("theta1[MQvalue]"), "theta1[MQvalue]");
  EXPECT_EQ(reference("_x2"), "_x2");
  EXPECT_EQ(reference("stepper[tops]"), "stepper[tops]");
}

TEST(Reference, Places) {
  auto src = source("  q1[arm]  ", "arg");
  Diagnostics d;
  auto r = parse_reference(src, 2, 9, d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->name.offset, 2u);
  EXPECT_EQ(r->name.key, "q1");
  ASSERT_TRUE(r->system);
  EXPECT_EQ(r->system->offset, 5u);
  EXPECT_EQ(r->system->key, "arm");
}

TEST(Reference, Errors) {
  EXPECT_EQ(reference("3x"),
            "arg:1:1: error: expected a variable name (x or x[system]), not '3x'\n  3x\n  ^~\n");
  EXPECT_EQ(reference(""),
            "arg:1:1: error: expected a variable name (x or x[system]), not ''\n  \n  ^\n");
  EXPECT_EQ(first_line(reference("x y")),
            "arg:1:1: error: expected a variable name (x or x[system]), not 'x y'");
  EXPECT_EQ(first_line(reference("x]")),
            "arg:1:1: error: expected a variable name (x or x[system]), not 'x]'");
  EXPECT_EQ(first_line(reference("x[a]b")),
            "arg:1:1: error: expected a variable name (x or x[system]), not 'x[a]b'");
  EXPECT_EQ(reference("x["), "arg:1:3: error: expected a system name after '['\n  x[\n    ^\n");
  EXPECT_EQ(first_line(reference("x[3]")), "arg:1:3: error: expected a system name after '['");
  EXPECT_EQ(reference("x[a"), "arg:1:4: error: expected ']' to close '[' at column 2\n  x[a\n     ^\n");
  EXPECT_EQ(first_line(reference("x[a b]")), "arg:1:5: error: expected ']' to close '[' at column 2");
  EXPECT_EQ(reference("end"),
            "arg:1:1: error: 'end' is a keyword and cannot name a variable\n  end\n  ^~~\n");
  EXPECT_EQ(first_line(reference("x[Sort]")),
            "arg:1:3: error: 'Sort' is a keyword and cannot name a system");
}

// ---- plot items ----------------------------------------------------------

TEST(PlotItem, Accepted) {
  EXPECT_EQ(plot_item("theta2"), "theta2");
  EXPECT_EQ(plot_item("x2(x1)"), "x2 against x1");
  EXPECT_EQ(plot_item("theta1[arm](t)"), "theta1[arm] against t");
  EXPECT_EQ(plot_item("y(x[b])"), "y against x[b]");
}

TEST(PlotItem, Places) {
  //                  0123456789012
  auto src = source("q1[arm](q2[b])", "arg");
  Diagnostics d;
  auto p = parse_plot_item(src, 0, 14, d);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->y.name.offset, 0u);
  EXPECT_EQ(p->y.system->offset, 3u);
  ASSERT_TRUE(p->x);
  EXPECT_EQ(p->x->name.offset, 8u);
  EXPECT_EQ(p->x->system->offset, 11u);
}

TEST(PlotItem, Errors) {
  EXPECT_EQ(plot_item("(x)"),
            "arg:1:1: error: expected a variable, or y(x) for a phase plot, not '(x)'\n  (x)\n"
            "  ^~~\n");
  EXPECT_EQ(first_line(plot_item("y(x)z")),
            "arg:1:1: error: expected a variable, or y(x) for a phase plot, not 'y(x)z'");
  EXPECT_EQ(first_line(plot_item("y(x)(z)")),
            "arg:1:1: error: expected a variable, or y(x) for a phase plot, not 'y(x)(z)'");
  EXPECT_EQ(plot_item("y("), "arg:1:3: error: expected a variable name after '('\n  y(\n    ^\n");
  EXPECT_EQ(first_line(plot_item("y(2)")), "arg:1:3: error: expected a variable name after '('");
  EXPECT_EQ(first_line(plot_item("y(x")), "arg:1:4: error: expected ')' to close '(' at column 2");
  EXPECT_EQ(first_line(plot_item("y(x,z)")), "arg:1:4: error: expected ')' to close '(' at column 2");
  EXPECT_EQ(first_line(plot_item("y(end)")),
            "arg:1:3: error: 'end' is a keyword and cannot name a variable");
  EXPECT_EQ(first_line(plot_item("y(x[)")), "arg:1:5: error: expected a system name after '['");
}

// ---- block specs ---------------------------------------------------------

TEST(BlockSpec, Accepted) {
  EXPECT_EQ(block_spec("arm"), "block arm");
  EXPECT_EQ(block_spec("arm()"), "block arm()");
  EXPECT_EQ(block_spec("springbeam(2,a)"), "block springbeam() <2> <a>");
  EXPECT_EQ(block_spec("robot=arm(two.dh,mq)"), "robot = block arm() <two.dh> <mq>");
  EXPECT_EQ(block_spec("left=Arm"), "left = block Arm");
  EXPECT_EQ(block_spec("arm(a,,b,)"), "block arm() <a> <b>");
  EXPECT_EQ(block_spec("springbeam( 2 , a )"), "block springbeam() <2> <a>");
  EXPECT_EQ(block_spec("arm(a, ,b)"), "block arm() <a> <b>");
  EXPECT_EQ(block_spec("arm(my file.dh,x=1,f\xc3\xa9.dh)"),
            "block arm() <my file.dh> <x=1> <f\xc3\xa9.dh>");
  EXPECT_EQ(block_spec("data.csv"), "file data.csv");
  EXPECT_EQ(block_spec("m=out/run 1.CSV"), "m = file out/run 1.CSV");
  EXPECT_EQ(block_spec("3=x.csv"), "file 3=x.csv");
  EXPECT_EQ(block_spec("a=b=c.csv"), "a = file b=c.csv");
}

TEST(BlockSpec, Places) {
  //                  0         1
  //                  0123456789012345678
  auto src = source("robot=arm(two.dh,mq)", "arg");
  Diagnostics d;
  auto b = parse_block_spec(src, 0, 20, d);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, ast::BlockSpec::Kind::Block);
  EXPECT_EQ(b->alias->offset, 0u);
  EXPECT_EQ(b->type.offset, 6u);
  EXPECT_EQ(b->type.key, "arm");
  ASSERT_EQ(b->args.size(), 2u);
  EXPECT_EQ(b->args[0].offset, 10u);
  EXPECT_EQ(b->args[0].end, 16u);
  EXPECT_EQ(b->args[1].offset, 17u);
  EXPECT_EQ(b->args[1].end, 19u);
  auto f = parse_block_spec(source("m=d.csv", "arg"), 0, 7, d);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, ast::BlockSpec::Kind::File);
  EXPECT_EQ(f->file.offset, 2u);
  EXPECT_EQ(f->file.end, 7u);
  EXPECT_TRUE(d.empty());
}

TEST(BlockSpec, Errors) {
  EXPECT_EQ(block_spec("arm(two.dh"),
            "arg:1:11: error: expected ')' to close '(' at column 4\n  arm(two.dh\n"
            "            ^\n");
  EXPECT_EQ(first_line(block_spec("arm(a(b))")),
            "arg:1:6: error: expected ')' to close '(' at column 4");
  EXPECT_EQ(block_spec("arm(a)b"),
            "arg:1:1: error: expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv, not 'arm(a)b'\n"
            "  arm(a)b\n  ^~~~~~~\n");
  EXPECT_EQ(first_line(block_spec("=arm")),
            "arg:1:1: error: expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv, not '=arm'");
  EXPECT_EQ(first_line(block_spec("x=3")),
            "arg:1:1: error: expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv, not 'x=3'");
  EXPECT_EQ(first_line(block_spec("a=b=c")),
            "arg:1:1: error: expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv, not 'a=b=c'");
  EXPECT_EQ(first_line(block_spec(".csv")),
            "arg:1:1: error: expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv, not '.csv'");
  EXPECT_EQ(block_spec("end=arm"),
            "arg:1:1: error: 'end' is a keyword and cannot name a system\n  end=arm\n  ^~~\n");
}

// ---- $ templates ---------------------------------------------------------

TEST(WordTemplate, Accepted) {
  EXPECT_EQ(word_template("out/run$i.csv"), "<out/run>$i<.csv>");
  EXPECT_EQ(word_template("${name}x"), "$name<x>");
  EXPECT_EQ(word_template("$$"), "<$>");
  EXPECT_EQ(word_template("a$$b$c$$"), "<a$b>$c<$>");
  EXPECT_EQ(word_template("$a$b"), "$a$b");
  EXPECT_EQ(word_template("$1x_2.t"), "$1x_2<.t>");
  EXPECT_EQ(word_template("${a b}"), "$a b");
  EXPECT_EQ(word_template("$${x}"), "<${x}>");
  EXPECT_EQ(word_template("plain"), "<plain>");
  EXPECT_EQ(word_template(""), "");
  EXPECT_EQ(word_template("Run $i of $N"), "<Run >$i< of >$N");
}

TEST(WordTemplate, PiecesAndPlaces) {
  //                  0         1
  //                  0123456789012345
  auto src = source("out/${Run}_$i$$", "arg");
  Diagnostics d;
  auto t = parse_word_template(src, 0, 15, d);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->has_names());
  ASSERT_EQ(t->pieces.size(), 5u);
  EXPECT_EQ(t->pieces[0].offset, 0u);
  EXPECT_EQ(t->pieces[0].end, 4u);
  EXPECT_EQ(t->pieces[1].kind, ast::TemplatePiece::Kind::Name);
  EXPECT_EQ(t->pieces[1].offset, 4u);
  EXPECT_EQ(t->pieces[1].end, 10u);
  EXPECT_EQ(t->pieces[1].name.offset, 6u);
  EXPECT_EQ(t->pieces[1].name.text, "Run");
  EXPECT_EQ(t->pieces[1].name.key, "run");
  EXPECT_EQ(t->pieces[2].text, "_");
  EXPECT_EQ(t->pieces[3].offset, 11u);
  EXPECT_EQ(t->pieces[3].end, 13u);
  EXPECT_EQ(t->pieces[3].name.offset, 12u);
  EXPECT_EQ(t->pieces[4].text, "$");
  EXPECT_EQ(t->pieces[4].offset, 13u);
  EXPECT_EQ(t->pieces[4].end, 15u);
  auto plain = parse_word_template(source("a$$b"), 0, 4, d);
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->has_names());
  EXPECT_TRUE(d.empty());
}

TEST(WordTemplate, Errors) {
  EXPECT_EQ(word_template("run${i.csv"),
            "arg:1:4: error: '${' without '}'\n  run${i.csv\n     ^~\n");
  EXPECT_EQ(first_line(word_template("${")), "arg:1:1: error: '${' without '}'");
  EXPECT_EQ(word_template("a$"), "arg:1:3: error: expected a name after '$'\n  a$\n    ^\n");
  EXPECT_EQ(first_line(word_template("$.csv")), "arg:1:2: error: expected a name after '$'");
  EXPECT_EQ(first_line(word_template("x$ y")), "arg:1:3: error: expected a name after '$'");
  EXPECT_EQ(word_template("a${}b"), "arg:1:4: error: expected a name after '$'\n  a${}b\n     ^\n");
}

// Every entry point reads only [begin, end): text around it is not looked at.
TEST(ArgumentForms, OnlyTheRangeIsRead) {
  auto src = source("plot x2(x1) y", "arg");
  Diagnostics d;
  auto p = parse_plot_item(src, 5, 11, d);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->y.name.text, "x2");
  EXPECT_EQ(p->x->name.offset, 8u);
  auto r = parse_reference(src, 12, 13, d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->name.text, "y");
  // An end past the text is the end of the text.
  auto t = parse_word_template(src, 12, 100, d);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->pieces.at(0).text, "y");
  EXPECT_TRUE(d.empty());
}

}  // namespace
}  // namespace clyde
