// System files: every statement kind, sections, continuation lines, line
// endings, case, places, and the three listings of the thesis appendix.
// g++ 12 at -O3 warns, falsely, on `"text" + std::string` (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "parse_test_util.hpp"

namespace clyde {
namespace {

using testing::dump;
using testing::system_file;

// SIMNON.md's first example.
const char* const kProc = R"(CONTINUOUS SYSTEM proc     " a first-order process
INPUT u
OUTPUT y
STATE x
DER dx
TIME t
dx = (k*u - x)/tau
y = x
k: 1                       " parameter default
tau: 2
x: 0                       " initial value of a state
END
)";

TEST(SystemFile, FirstOrderProcess) {
  auto p = system_file(kProc);
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "continuous proc\n"
            "  input u\n"
            "  output y\n"
            "  state x\n"
            "  der dx\n"
            "  time t\n"
            "  dx = (/ (- (* k u) x) tau)\n"
            "  y = x\n"
            "  k: 1\n"
            "  tau: 2\n"
            "  x: 0\n");
}

TEST(SystemFile, Places) {
  auto p = system_file(kProc);
  ASSERT_EQ(p.file.systems.size(), 1u);
  const ast::System& s = p.file.systems[0];
  const std::string text = kProc;
  EXPECT_EQ(s.offset, 0u);
  EXPECT_EQ(s.name.offset, text.find("proc"));
  EXPECT_EQ(s.end_offset, text.find("END"));
  EXPECT_EQ(s.declarations[1].offset, text.find("OUTPUT"));
  EXPECT_EQ(s.declarations[1].names[0].offset, text.find("OUTPUT y") + 7);
  EXPECT_EQ(s.assignments[0].offset, text.find("dx ="));
  EXPECT_EQ(s.assignments[0].target.name.offset, text.find("dx ="));
  EXPECT_EQ(s.assignments[0].value.offset, text.find("(k*u"));
  EXPECT_EQ(s.assignments[0].value.end, text.find("\ny = x"));
  EXPECT_EQ(s.values[1].offset, text.find("tau: 2"));
  EXPECT_EQ(s.values[1].name.offset, text.find("tau: 2"));
  EXPECT_EQ(s.values[1].value.offset, text.find("tau: 2") + 5);
  EXPECT_EQ(s.values[1].value.end, text.find("tau: 2") + 6);
  EXPECT_EQ(p.file.source->name(), "t.t");
}

// SIMNON.md's discrete PI controller: NEW, TSAMP, INITIAL ... SORT.
TEST(SystemFile, DiscreteWithSections) {
  auto p = system_file(R"(DISCRETE SYSTEM pi
INPUT yr y
OUTPUT u
STATE i
NEW ni
TIME t
TSAMP ts
INITIAL
ki = k*h/ti
SORT
e = yr - y
v = k*e + i
u = IF v < -ulim THEN -ulim ELSE IF v > ulim THEN ulim ELSE v
ni = i + ki*e
ts = t + h
k: 1
ti: 5
h: 0.2
ulim: 2
END
)");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "discrete pi\n"
            "  input yr y\n"
            "  output u\n"
            "  state i\n"
            "  new ni\n"
            "  time t\n"
            "  tsamp ts\n"
            "  INITIAL\n"
            "  SORT\n"
            "  ki =i (/ (* k h) ti)\n"
            "  e = (- yr y)\n"
            "  v = (+ (* k e) i)\n"
            "  u = (if (< v (- ulim)) (- ulim) (if (> v ulim) ulim v))\n"
            "  ni = (+ i (* ki e))\n"
            "  ts = (+ t h)\n"
            "  k: 1\n"
            "  ti: 5\n"
            "  h: 0.2\n"
            "  ulim: 2\n");
  const ast::System& s = p.file.systems[0];
  ASSERT_EQ(s.sections.size(), 2u);
  EXPECT_EQ(s.sections[0].starts, ast::Section::Initial);
  EXPECT_EQ(s.sections[1].starts, ast::Section::Dynamic);
  EXPECT_EQ(s.kind, ast::SystemKind::Discrete);
}

TEST(SystemFile, InitialToTheEndWithoutSort) {
  auto p = system_file("continuous system a\nx = 1\ninitial\ny = 2\nz: 3\nend\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file), "continuous a\n  INITIAL\n  x = 1\n  y =i 2\n  z: 3\n");
}

TEST(SystemFile, Connecting) {
  auto p = system_file(R"(CONNECTING SYSTEM loop
TIME t
yr[pi] = IF t < 1 THEN 0 ELSE 1
y[pi] = y[proc]
u[proc] = u[pi]
END
)");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "connecting loop\n"
            "  time t\n"
            "  yr[pi] = (if (< t 1) 0 1)\n"
            "  y[pi] = y[proc]\n"
            "  u[proc] = u[pi]\n");
  const ast::Assignment& a = p.file.systems[0].assignments[0];
  ASSERT_TRUE(a.target.system);
  EXPECT_EQ(a.target.system->key, "pi");
  EXPECT_EQ(a.offset, 30u);
}

TEST(SystemFile, EveryDeclarationKindAddsUp) {
  auto p = system_file(
      "continuous system a\ninput u1 u2\ninput u3\noutput y\nstate x1 x2\nder d1 d2\n"
      "new n\ntime t\ntsamp ts\nend\n");
  EXPECT_EQ(p.errors, "");
  const auto& d = p.file.systems[0].declarations;
  ASSERT_EQ(d.size(), 8u);
  const ast::DeclKind kinds[] = {ast::DeclKind::Input, ast::DeclKind::Input, ast::DeclKind::Output,
                                 ast::DeclKind::State, ast::DeclKind::Der,   ast::DeclKind::New,
                                 ast::DeclKind::Time,  ast::DeclKind::Tsamp};
  for (size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d[i].kind, kinds[i]) << i;
  EXPECT_EQ(d[0].names.size(), 2u);
  EXPECT_EQ(d[1].names[0].text, "u3");
}

TEST(SystemFile, ValuesAreConstantExpressions) {
  auto p = system_file("continuous system a\ntheta0: -pi/2\nk: 2*(1+1e-3)\nm:-1\nend\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "continuous a\n  theta0: (/ (- pi) 2)\n  k: (* 2 (+ 1 0.001))\n  m: (- 1)\n");
}

TEST(SystemFile, KeywordsInAnyCaseNamesKeepTheirSpelling) {
  auto p = system_file(
      "Continuous System ArmSys\nInPut Torque1\nSTATE Theta\nder dTheta\ntIME T\n"
      "dTheta = IF Theta > 0 then -Torque1 ELSE torque1 AND NOT t\nENd\n");
  EXPECT_EQ(p.errors, "");
  const ast::System& s = p.file.systems[0];
  EXPECT_EQ(s.name.text, "ArmSys");
  EXPECT_EQ(s.name.key, "armsys");
  EXPECT_EQ(s.declarations[0].names[0].text, "Torque1");
  EXPECT_EQ(s.declarations[0].names[0].key, "torque1");
  EXPECT_EQ(dump(p.file).substr(dump(p.file).find("  dTheta =")),
            "  dTheta = (if (> Theta 0) (- Torque1) (and torque1 (not t)))\n");
}

TEST(SystemFile, ContinuationLines) {
  auto p = system_file(R"(continuous system a
" after a binary operator, with a comment at its end
x1 = a +    " more below
     b
" inside parentheses, over blank and comment lines
x2 = f(a,

       " the second argument
       b
      )
" after '=' and after ':'
x3 =
  c * d
k:
  2
" after IF, THEN, ELSE, NOT, AND, OR, relations, ** and ^
x4 = IF
  p THEN
  1 ELSE
  2
x5 = NOT
  p AND
  q OR
  r <
  s
x6 = a **
  2 ^
  3
x7 = a[sys
  ]
end
)");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file),
            "continuous a\n"
            "  x1 = (+ a b)\n"
            "  x2 = (f() a b)\n"
            "  x3 = (* c d)\n"
            "  x4 = (if p 1 2)\n"
            "  x5 = (or (and (not p) q) (< r s))\n"
            "  x6 = (^ a (^ 2 3))\n"
            "  x7 = a[sys]\n"
            "  k: 2\n");
}

// A new statement never continues an unfinished one; the unfinished one is
// reported where it stops and the next one parses.
TEST(SystemFile, ContinuationStopsAtAStatement) {
  auto p = system_file("continuous system a\nx = (b +\ny = 2\nz = c *\nEND\n");
  EXPECT_EQ(p.errors,
            "t.t:2:9: error: expected an expression after '+'\n  x = (b +\n          ^\n"
            "t.t:4:8: error: expected an expression after '*'\n  z = c *\n         ^\n");
}

TEST(SystemFile, LineEndings) {
  const std::string unix_text =
      "\" header comment\ncontinuous system a\ninput u\nx = (u +\n  1)\n\n  y: 2 \" c\nend\n"
      "continuous system b\nz = 1 +\nend";
  std::string crlf = unix_text, cr = unix_text;
  for (size_t i = crlf.find('\n'); i != std::string::npos; i = crlf.find('\n', i + 2))
    crlf.replace(i, 1, "\r\n");
  for (char& c : cr)
    if (c == '\n') c = '\r';
  const std::string expected_tree = "continuous a\n  input u\n  x = (+ u 1)\n  y: 2\n";
  const std::string expected_errors =
      "t.t:10:8: error: expected an expression after '+'\n  z = 1 +\n         ^\n";
  for (const std::string* text :
       {&unix_text, static_cast<const std::string*>(&crlf), static_cast<const std::string*>(&cr)}) {
    auto p = system_file(*text);
    EXPECT_EQ(dump(p.file), expected_tree);
    EXPECT_EQ(p.errors, expected_errors);
  }
}

TEST(SystemFile, EmptyAndCommentOnlyFilesAreErrorsAtTheirStart) {
  for (const char* text : {"", "\n\n", "\r\n\r\n"}) {
    auto p = system_file(text, "e.t");
    EXPECT_EQ(p.errors, "e.t:1:1: error: 'e.t' is empty\n  \n  ^\n") << text;
    EXPECT_TRUE(p.file.systems.empty());
  }
  EXPECT_EQ(testing::system_errors("\t "), "t.t:1:1: error: 't.t' is empty\n    \n  ^\n");
  auto p = system_file("\" nothing here\n  \t\n\"\n");
  EXPECT_EQ(p.errors, "t.t:1:1: error: 't.t' holds only comments\n  \" nothing here\n  ^\n");
  EXPECT_EQ(p.error_count, 1u);
  EXPECT_TRUE(p.file.systems.empty());
}

TEST(SystemFile, SeveralSystemsAndEndWithComment) {
  auto p = system_file(
      "continuous system a\nx = 1\nEND \" end of a\n\n\" between\ndiscrete system b\n"
      "y = 2\nend\n\" after\n");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file), "continuous a\n  x = 1\ndiscrete b\n  y = 2\n");
}

TEST(SystemFile, SystemWithoutStatements) {
  auto p = system_file("connecting system c\nend");
  EXPECT_EQ(p.errors, "");
  EXPECT_EQ(dump(p.file), "connecting c\n");
}

TEST(SystemFile, LooksLikeSystemFile) {
  EXPECT_TRUE(looks_like_system_file(Source("a", kProc)));
  EXPECT_TRUE(looks_like_system_file(Source("a", "\" c\n\n  discrete system x\n")));
  EXPECT_TRUE(looks_like_system_file(Source("a", "\r\nConnecting System x\r\n")));
  EXPECT_FALSE(looks_like_system_file(Source("a", "syst a b\n")));
  EXPECT_FALSE(looks_like_system_file(Source("a", "")));
  EXPECT_FALSE(looks_like_system_file(Source("a", "continuousx system a\n")));
  EXPECT_FALSE(looks_like_system_file(Source("a", "\" continuous system\nplot x\n")));
}

TEST(SystemFile, FileStart) {
  EXPECT_EQ(file_start(Source("a", kProc)), FileStart::System);
  EXPECT_EQ(file_start(Source("a", "\r\nConnecting System x\r\n")), FileStart::System);
  // Near CONTINUOUS, DISCRETE or CONNECTING, or any word before SYSTEM.
  EXPECT_EQ(file_start(Source("a", "CONTINOUS SYSTEM kw\n")), FileStart::MisspeltSystem);
  EXPECT_EQ(file_start(Source("a", "\" c\n  discrte x\n")), FileStart::MisspeltSystem);
  EXPECT_EQ(file_start(Source("a", "continuousx system a\n")), FileStart::MisspeltSystem);
  EXPECT_EQ(file_start(Source("a", "cont system a\n")), FileStart::MisspeltSystem);
  EXPECT_EQ(file_start(Source("a", "")), FileStart::Empty);
  EXPECT_EQ(file_start(Source("a", " \t\r\n\" only a comment\n\n")), FileStart::Empty);
  // Command files, and SYSTEM only on a later line.
  EXPECT_EQ(file_start(Source("a", "syst a b\n")), FileStart::Other);
  EXPECT_EQ(file_start(Source("a", "MACRO m\nEND\n")), FileStart::Other);
  EXPECT_EQ(file_start(Source("a", "plot x\nsystem\n")), FileStart::Other);
  EXPECT_EQ(file_start(Source("a", "x = 1\n")), FileStart::Other);
  EXPECT_EQ(file_start(Source("a", "\x01continuous system a\n")), FileStart::Other);
}

// ---- the thesis appendix -------------------------------------------------

// A repaired listing as it is in scripts/thesis.
std::string listing(const std::string& name) {
  std::ifstream in(std::string(CLYDE_SOURCE_DIR) + "/scripts/thesis/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << name;
  return text.str();
}

// ThreeLinkSys as printed in the appendix, with the blank line the OCR puts
// after every line, repaired only where the OCR set it as LaTeX.

const char* const kThreeLinkSys = R"(CONTINUOUS SYSTEM ThreeLinkSys

"

"THIS IS THE SYSTEM FOR SOLVING THE EQUATION (3-1).

"INPUT THE TERMS OF M(theta)^-1, AND Q(theta, thetadot),

"MMij IS THE TERM OF iTH ROW jTH COLUMN OF M(theta)^-1,

"Qi IS THE iTH TERM OF Q(theta, thetadot).

input MM11 MM12 MM13 MM21 MM22 MM23 MM31 MM32 MM33 Q1 Q2 Q3

"DEFINE STATES AND DERIVATIVES.

state theta1 theta2 theta3 thetadot1 thetadot2 thetadot3

der dtheta1 dtheta2 dtheta3 dthetadot1 dthetadot2 dthetadot3

"DEFINE THE SYSTEM'S TIME t.

time t

"THE EQUATION OF (3-1).

dtheta1 = thetadot1

dtheta2 = thetadot2

dtheta3 = thetadot3

dthetadot1 = MM11*(torque1-Q1)+MM12*(torque2-Q2)+MM13*(torque3-Q3)

dthetadot2 = MM21*(torque1-Q1)+MM22*(torque2-Q2)+MM23*(torque3-Q3)

dthetadot3 = MM31*(torque1-Q1)+MM32*(torque2-Q2)+MM33*(torque3-Q3)

"GIVE THE VALUES OF ALL CONSTANTS.

t1:0

t2:0

t3:0

end

"END OF THE PROGRAMME.
)";



TEST(Thesis, ThreeLinkSys) {
  auto p = system_file(kThreeLinkSys, "threelinksys.t");
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.file.systems.size(), 1u);
  const ast::System& s = p.file.systems[0];
  EXPECT_EQ(s.name.text, "ThreeLinkSys");
  ASSERT_EQ(s.declarations.size(), 4u);
  EXPECT_EQ(s.declarations[0].names.size(), 12u);
  EXPECT_EQ(s.declarations[1].names.size(), 6u);
  EXPECT_EQ(s.declarations[2].names.size(), 6u);
  EXPECT_EQ(s.assignments.size(), 6u);
  EXPECT_EQ(s.values.size(), 3u);
  EXPECT_EQ(testing::tree(s.assignments[3].value),
            "(+ (+ (* MM11 (- torque1 Q1)) (* MM12 (- torque2 Q2))) (* MM13 (- torque3 Q3)))");
}

TEST(Thesis, MQValue) {
  auto p = system_file(listing("MQValue.t"), "mqvalue.t");
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.file.systems.size(), 1u);
  const ast::System& s = p.file.systems[0];
  EXPECT_EQ(s.assignments.size(), 39u);
  EXPECT_EQ(s.values.size(), 16u);
  EXPECT_EQ(s.assignments[36].target.name.text, "Q32");
  EXPECT_EQ(testing::tree(s.assignments[36].value),
            "(* (* m3 l3) (+ (* (* (* (* 2 (sin() (+ (* 2 theta2) theta3))) l2) thetadot1) "
            "thetadot1) (* (* 4 (cos() (+ theta2 theta3))) G)))");
  EXPECT_EQ(s.assignments[28].target.name.text, "Q1");
  EXPECT_EQ(testing::tree(s.assignments[28].value), "(/ (+ (+ (+ (+ Q11 Q12) Q13) Q14) Q15) 4)");
  // Unary minus binds looser than power: -sin(...) * ... * l3^2.
  EXPECT_EQ(testing::tree(s.assignments[23].value),
            "(* (* (* (* (- (sin() (* 2 (+ theta2 theta3)))) thetadot1) m3) (^ l3 2)) "
            "(+ thetadot2 thetadot3))");
}

TEST(Thesis, ConnectingSys) {
  auto p = system_file(listing("ConnectingSys.t"), "consys.t");
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.file.systems.size(), 1u);
  const ast::System& s = p.file.systems[0];
  EXPECT_EQ(s.kind, ast::SystemKind::Connecting);
  EXPECT_EQ(s.assignments.size(), 18u);
  for (const ast::Assignment& a : s.assignments) {
    ASSERT_TRUE(a.target.system);
    ASSERT_TRUE(std::get<ast::Ref>(a.value.node).system);
  }
}

TEST(Thesis, AllThreeInOneFile) {
  auto p = system_file(listing("ThreeLinkSys.t") + listing("MQValue.t") + listing("ConnectingSys.t"));
  EXPECT_EQ(p.errors, "");
  ASSERT_EQ(p.file.systems.size(), 3u);
  EXPECT_EQ(p.file.systems[2].name.key, "connectingsys");
}

}  // namespace
}  // namespace clyde
