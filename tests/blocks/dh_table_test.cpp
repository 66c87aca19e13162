// Arm tables: the documented example, bit-exact round trips, expressions,
// and the exact text of each error (file:line:col).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "blocks/arm/dh_table.hpp"
#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/thesis.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace clyde::blocks::arm {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_same(const Chain& a, const Chain& b) {
  ASSERT_EQ(a.links.size(), b.links.size());
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.end_mass, b.end_mass);
  EXPECT_EQ(a.end_point, b.end_point);
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    const Link &x = a.links[i], &y = b.links[i];
    EXPECT_EQ(x.joint, y.joint) << i;
    EXPECT_EQ(x.a, y.a) << i;
    EXPECT_EQ(x.alpha, y.alpha) << i;
    EXPECT_EQ(x.d, y.d) << i;
    EXPECT_EQ(x.theta, y.theta) << i;
    EXPECT_EQ(x.mass, y.mass) << i;
    EXPECT_EQ(x.com, y.com) << i;
    EXPECT_EQ(x.inertia, y.inertia) << i;
    EXPECT_EQ(x.friction, y.friction) << i;
    EXPECT_EQ(x.spring, y.spring) << i;
    EXPECT_EQ(x.rest, y.rest) << i;
    EXPECT_EQ(x.damper, y.damper) << i;
  }
}

// Only the first error, for the pinned-message tests.
std::string first_error(const std::string& text) {
  const DhTable t = parse_dh_table(text, "arm.dh");
  return t.errors.empty() ? "no error" : t.errors.front();
}

TEST(DhTable, ReadsTheDocumentedExample) {
  const char* text =
      "\" a two-link arm\n"
      "gravity 0 0 -9.81          \" optional, base frame; this is the default\n"
      "end_point 0.4 0 0          \" optional, in the last frame; default 0 0 0\n"
      "end_mass 0.2               \" optional; default 0\n"
      "\"   a    alpha  d    theta mass  cx     cy  cz  Ixx  Iyy    Izz\n"
      "R   0    pi/2   0.3  0     5     0     -0.15 0  0.04 0      0.04\n"
      "R   0.5  0      0    0     1    -0.25   0   0   0    0.02   0.02  friction=0.1\n"
      "P   0    0      0.1  0     1     0      0   0   0.01 0.01   0.01  0 0 0.001 spring=100 "
      "rest=0.2\n";
  const DhTable t = parse_dh_table(text, "example.dh");
  ASSERT_TRUE(t.ok()) << t.errors.front();
  const Chain& c = t.chain;
  ASSERT_EQ(c.joints(), 3);
  EXPECT_EQ(c.end_point, Eigen::Vector3d(0.4, 0, 0));
  EXPECT_EQ(c.end_mass, 0.2);
  EXPECT_EQ(c.links[0].alpha, kPi / 2);
  EXPECT_EQ(c.links[0].com, Eigen::Vector3d(0, -0.15, 0));
  EXPECT_EQ(c.links[1].friction, 0.1);
  EXPECT_EQ(c.links[2].joint, Link::Joint::Prismatic);
  EXPECT_EQ(c.links[2].inertia(1, 2), 0.001);
  EXPECT_EQ(c.links[2].inertia(2, 1), 0.001);
  EXPECT_EQ(c.links[2].spring, 100);
  EXPECT_EQ(c.links[2].rest, 0.2);
  EXPECT_EQ(check(c), "");
}

TEST(DhTable, EvaluatesConstantExpressions) {
  const DhTable t = parse_dh_table(
      "R -0.5*0.3 -pi/2 2^3^2/512 (1+2)*pi/3 5*0.3^2/12 -2^2 +1e-3 .5 1 1 1 spring=1/4\n", "x");
  ASSERT_TRUE(t.ok()) << t.errors.front();
  const Link& l = t.chain.links[0];
  EXPECT_EQ(l.a, -0.5 * 0.3);
  EXPECT_EQ(l.alpha, -kPi / 2);
  EXPECT_EQ(l.d, 1.0);  // 2^(3^2) / 512
  EXPECT_EQ(l.theta, 3 * kPi / 3);
  EXPECT_EQ(l.mass, 5 * std::pow(0.3, 2) / 12);
  EXPECT_EQ(l.com, Eigen::Vector3d(-4, 1e-3, 0.5));
  EXPECT_EQ(l.spring, 0.25);
}

TEST(DhTable, RoundTripsBitForBit) {
  std::mt19937_64 rng(77);
  test::RandomChainOptions o;
  o.friction = o.springs = true;
  for (int k = 0; k < 20; ++k) {
    const Chain chain = test::random_chain(1 + k % 8, rng, o);
    const std::string text = write_dh_table(chain);
    const DhTable back = parse_dh_table(text, "written.dh");
    ASSERT_TRUE(back.ok()) << back.errors.front() << "\n" << text;
    expect_same(chain, back.chain);
    EXPECT_EQ(write_dh_table(back.chain), text);
  }
  // The thesis arm: angles come out as multiples of pi.
  const Chain thesis = thesis_three_link(5, 1, 0.5, 0.3, 0.5, 0.4, 9.8, 0.0375, 0, 0.0375, 0,
                                         1.0 / 48, 1.0 / 48, 0, 1.0 / 150, 1.0 / 150);
  const std::string text = write_dh_table(thesis);
  EXPECT_NE(text.find("R 0 pi/2 0.3 0 5 0 -0.15 0 0.0375 0 0.0375\n"), std::string::npos) << text;
  const DhTable back = parse_dh_table(text, "thesis.dh");
  ASSERT_TRUE(back.ok());
  expect_same(thesis, back.chain);
}

TEST(DhTable, ReadsFilesAndCrLfLines) {
  const std::string path = ::testing::TempDir() + "/clyde_arm_table.dh";
  {
    std::ofstream out(path, std::ios::binary);
    out << "\" CRLF\r\nR 1 0 0 0 1 0 0 0 0 0 0\r\nR 1 0 0 0 1 0 0 0 0 0 0 fiction=1\r\n";
  }
  const DhTable t = read_dh_table(path);
  ASSERT_EQ(t.errors.size(), 1u);
  EXPECT_EQ(t.errors[0], path + ":3:25: error: unknown setting 'fiction'; a joint line takes "
                                "friction=, spring=, rest= and damper=");
  EXPECT_EQ(read_dh_table("/nonexistent/arm.dh").errors.at(0),
            "/nonexistent/arm.dh: error: cannot open the file (No such file or directory)");
}

TEST(DhTable, ErrorsNameFileLineAndColumn) {
  const std::string ok = "R 0 0 0 0 1 0 0 0 0.1 0.1 0.1\n";
  // Missing columns.
  EXPECT_EQ(first_error(ok + "R 0 0 0 0 1 0 0 0 0.1 0.1\n"),
            "arm.dh:2:26: error: expected a number for 'Izz', found the end of the line");
  EXPECT_EQ(first_error("P 0 0 0 0 1   \" only the mass\n"),
            "arm.dh:1:12: error: expected a number for 'cx', found the end of the line");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 0 0\n"),
            "arm.dh:1:34: error: expected a number for 'Iyz', found the end of the line (the "
            "off-diagonal inertias come as three: Ixy Ixz Iyz)");
  // Bad numbers.
  EXPECT_EQ(first_error("R 0 0 0 0 x 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:11: error: expected a number for 'mass', found 'x'");
  EXPECT_EQ(first_error("R 0 pi/ 0 0 1 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:8: error: expected a number for 'alpha', found the end of 'pi/'");
  EXPECT_EQ(first_error("R 0 0 0 0 2x 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:12: error: expected an operator (+ - * / ^) or the end of the value for "
            "'mass', found 'x'");
  EXPECT_EQ(first_error("R (1+2 0 0 0 1 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:7: error: expected ')' to close the '(' at offset 1 of '(1+2', found its "
            "end");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 friction=1/0\n"),
            "arm.dh:1:40: error: the value for 'friction' is not a finite number ('1/0')");
  EXPECT_EQ(first_error("R -0.5 * 0.3 0 0 1 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:8: error: expected a number for 'alpha', found '*' (write an expression "
            "without spaces, as -0.5*0.3)");
  // Unknown joint letter and settings.
  EXPECT_EQ(first_error(ok + "X 0 0 0 0 1 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:2:1: error: unknown joint type 'X'; a joint is R (revolute) or P (prismatic)");
  EXPECT_EQ(first_error("  revolute 0 0 0 0 1 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:3: error: unknown setting 'revolute'; a line starts with R, P, gravity, "
            "end_point or end_mass");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 0 0 0 7\n"),
            "arm.dh:1:37: error: expected a setting friction=, spring=, rest= or damper=, found "
            "'7'");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 spring=1 spring=2\n"),
            "arm.dh:1:40: error: spring is given twice on this line");
  EXPECT_EQ(first_error("gravity 0 0 -9.8\n" + ok + "gravity 0 0 -1\n"),
            "arm.dh:3:1: error: gravity is given twice (first on line 1)");
  EXPECT_EQ(first_error(ok + "end_point 0 0\n"),
            "arm.dh:2:14: error: expected a number for 'end_point z', found the end of the line");
  EXPECT_EQ(first_error(ok + "end_mass 1 2\n"),
            "arm.dh:2:12: error: unexpected '2' after end_mass's value");
  EXPECT_EQ(first_error(ok + "end_mass -1\n"),
            "arm.dh:2:10: error: the end mass is -1; it cannot be negative");
  // Physics, pointing at the offending column.
  EXPECT_EQ(first_error(ok + "R 0 0 0 0 1 0 0 0 -0.1 0.1 0.1\n"),
            "arm.dh:2:19: error: link 2: the inertia is not positive semi-definite (its "
            "principal moments are -0.1, 0.1, 0.1)");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 0.2 0 0\n"),
            "arm.dh:1:19: error: link 1: the inertia is not positive semi-definite (its "
            "principal moments are -0.1, 0.1, 0.3)");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.5\n"),
            "arm.dh:1:19: error: link 1: the inertia's principal moments 0.1, 0.1, 0.5 break "
            "the triangle inequality (the two smaller must add up to at least the largest); no "
            "rigid body has them");
  EXPECT_EQ(first_error("R 0 0 0 0 -2 0 0 0 0.1 0.1 0.1\n"),
            "arm.dh:1:11: error: link 1: the mass is -2; it cannot be negative");
  EXPECT_EQ(first_error("R 0 0 0 0 1 0 0 0 0.1 0.1 0.1 damper=-1\n"),
            "arm.dh:1:31: error: link 1: the damper is -1; it cannot be negative");
  // Nothing to read.
  EXPECT_EQ(first_error("\" only a comment\n\n"),
            "arm.dh:1:1: error: the table has no joint lines (a joint line starts with R or P)");
}

TEST(DhTable, ReportsEveryBadLine) {
  const DhTable t = parse_dh_table(
      "R 0 0 0 0 x 0 0 0 0.1 0.1 0.1\nR 0 0 0 0 1 0 0 0 0.1 0.1 0.1\nQ\n", "arm.dh");
  ASSERT_EQ(t.errors.size(), 2u);
  EXPECT_EQ(t.errors[0].substr(0, 13), "arm.dh:1:11: ");
  EXPECT_EQ(t.errors[1].substr(0, 12), "arm.dh:3:1: ");
}

}  // namespace
}  // namespace clyde::blocks::arm
