// The three-link arm of thesis section 3.3.1 derived by dyngen against the
// repaired MQValue listing (scripts/thesis/MQValue.t) and against the
// numeric forms printed in 3.3.1 b).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "blocks/arm/symbolic/trig_form.hpp"

namespace clyde::blocks::arm::symbolic {
namespace {

using GiNaC::ex;

// Section 3.3.1 a): twists pi/2, 0, 0; thin rods with the centre of mass
// at mid-length (frame 1's y is the vertical); every other entry a symbol.
const char* kThreeLink =
    "gravity 0 0 -G\n"
    "R 0  pi/2 l1 0 m1 0 -l1/2 0 I1X I1Y I1Z\n"
    "R l2 0    0  0 m2 -l2/2 0 0 I2X I2Y I2Z\n"
    "R l3 0    0  0 m3 -l3/2 0 0 I3X I3Y I3Z\n";

// The listing's assignments, each with the earlier ones substituted, in the
// symbols of a table read with the same names.
std::map<std::string, ex> listing(std::map<std::string, GiNaC::symbol>& symbols) {
  std::ifstream in(std::string(CLYDE_SOURCE_DIR) + "/scripts/thesis/MQValue.t");
  EXPECT_TRUE(in.good());
  std::map<std::string, ex> defs;
  GiNaC::exmap earlier;
  for (int i = 1; i <= 3; ++i) {
    symbols.emplace("theta" + std::to_string(i), GiNaC::symbol("theta" + std::to_string(i)));
    symbols.emplace("thetadot" + std::to_string(i), GiNaC::symbol("thetadot" + std::to_string(i)));
    earlier[symbols.at("theta" + std::to_string(i))] = joint(i).q;
    earlier[symbols.at("thetadot" + std::to_string(i))] = joint(i).qd;
  }
  std::string line;
  while (std::getline(in, line)) {
    if (line.find('"') != std::string::npos) line = line.substr(0, line.find('"'));
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    const std::string name = line.substr(0, eq);
    const ex e = parse_expression(line.substr(eq + 3), symbols).subs(earlier);
    defs[name] = e;
    earlier[symbols.emplace(name, GiNaC::symbol(name)).first->second] = e;
  }
  return defs;
}

SymTable read(const std::string& text) {
  SymTable t = parse_sym_table(text, "three.dh");
  EXPECT_TRUE(t.ok()) << (t.errors.empty() ? "" : t.errors[0]);
  return t;
}

// The table's symbols by name, to put the listing in the same symbols.
std::map<std::string, GiNaC::symbol> symbols_of(const SymChain& ch) {
  std::map<std::string, GiNaC::symbol> out;
  for (const GiNaC::symbol& s : ch.parameters) out.emplace(s.get_name(), s);
  return out;
}

TEST(DyngenThesis, ThreeLinkSymbolicEqualsTheRepairedListing) {
  const SymTable t = read(kThreeLink);
  auto symbols = symbols_of(t.chain);
  const std::map<std::string, ex> l = listing(symbols);
  for (Method method : {Method::NewtonEuler, Method::LagrangeEuler}) {
    const Dynamics d = derive(t.chain, method);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const std::string name = "M" + std::to_string(i + 1) + std::to_string(j + 1);
        ASSERT_TRUE(l.count(name)) << name;
        EXPECT_TRUE(laurent(d.M(i, j) - l.at(name), 3).is_zero()) << name << ": " << d.M(i, j);
      }
      const std::string name = "Q" + std::to_string(i + 1);
      ASSERT_TRUE(l.count(name)) << name;
      EXPECT_TRUE(laurent(d.q[static_cast<std::size_t>(i)] - l.at(name), 3).is_zero()) << name;
    }
  }
}

// The typos of section 3.3.1 a) as printed, found again: M(2,2) printed
// with 4 I2x (the listing and the derivation have 4 I2z), Q(1,1)'s first
// term printed with cos 2(q2+q3) (sin), Q(2,1) printed without the
// sin 2 q2 term.
TEST(DyngenThesis, FindsTheTyposOfSection3_3_1a) {
  const SymTable t = read(kThreeLink);
  const Dynamics d = derive(t.chain, Method::NewtonEuler);
  auto s = symbols_of(t.chain);
  const ex m2 = s.at("m2"), m3 = s.at("m3"), l2 = s.at("l2"), l3 = s.at("l3"),
           I2X = s.at("I2X"), I2Y = s.at("I2Y"), I2Z = s.at("I2Z"), I3X = s.at("I3X"),
           I3Y = s.at("I3Y"), I3Z = s.at("I3Z");
  const ex q2 = joint(2).q, q3 = joint(3).q, qd1 = joint(1).qd, qd2 = joint(2).qd, qd3 = joint(3).qd;
  const ex printed_m22 =
      (4 * m3 * l2 * l3 * cos(q3) + m2 * l2 * l2 + 4 * m3 * l2 * l2 + m3 * l3 * l3 + 4 * I2X + 4 * I3Z) / 4;
  const ex m22_difference = laurent(d.M(1, 1) - printed_m22, 3);
  EXPECT_TRUE(laurent(m22_difference - (I2Z - I2X), 3).is_zero()) << m22_difference;
  const ex a = m3 * l3 * l3 - 4 * I3X + 4 * I3Y;
  const auto q1_with = [&](const ex& first) {
    return -(a * (qd2 + qd3) * qd1 * first + 2 * m3 * l2 * l3 * (2 * qd2 + qd3) * qd1 * sin(2 * q2 + q3) +
             (m2 * l2 * l2 + 4 * m3 * l2 * l2 - 4 * I2X + 4 * I2Y) * qd1 * qd2 * sin(2 * q2) +
             2 * m3 * l2 * l3 * qd1 * qd3 * sin(q3)) / 4;
  };
  EXPECT_FALSE(laurent(d.q[0] - q1_with(cos(2 * (q2 + q3))), 3).is_zero());
  EXPECT_TRUE(laurent(d.q[0] - q1_with(sin(2 * (q2 + q3))), 3).is_zero());
  // Q(2,1) as printed (thesis text line 508); the derivation has one term
  // more, the one b) prints as 5833 sin 2 q2 qd1^2 / 4000.
  const ex G = s.at("G");
  const ex printed_q2 = (a * qd1 * qd1 * sin(2 * (q2 + q3)) + 4 * m3 * l2 * l3 * qd1 * qd1 * sin(2 * q2 + q3) -
                         4 * m3 * l2 * l3 * (2 * qd2 + qd3) * qd3 * sin(q3) + 4 * m3 * l3 * G * cos(q2 + q3) +
                         4 * (m2 + 2 * m3) * l2 * G * cos(q2)) / 8;
  const ex missing = (m2 * l2 * l2 + 4 * m3 * l2 * l2 - 4 * I2X + 4 * I2Y) * qd1 * qd1 * sin(2 * q2) / 8;
  EXPECT_FALSE(laurent(d.q[1] - printed_q2, 3).is_zero());
  EXPECT_TRUE(laurent(d.q[1] - printed_q2 - missing, 3).is_zero()) << laurent(d.q[1] - printed_q2, 3);
}

// Section 3.3.1 b): the listing's values (G kept a symbol, as b) prints g).
TEST(DyngenThesis, ThreeLinkNumericIsSection3_3_1b) {
  const std::string values =
      "value l1 0.3\nvalue l2 0.5\nvalue l3 0.4\nvalue m1 25\nvalue m2 5\nvalue m3 10\n"
      "value I1X 0.1875\nvalue I1Y 0\nvalue I1Z 0.1875\nvalue I2X 0\nvalue I2Y 0.104\n"
      "value I2Z 0.104\nvalue I3X 0\nvalue I3Y 0.133\nvalue I3Z 0.133\n";
  const SymTable t = read(std::string(kThreeLink) + values);
  GiNaC::exmap numbers;
  ex G = 0;
  for (const GiNaC::symbol& p : t.chain.parameters) {
    if (p.get_name() == "G") G = p;
    else numbers[p] = t.chain.values.at(p.get_name());
  }
  const Dynamics d = derive(t.chain, Method::NewtonEuler);
  const ex q2 = joint(2).q, q3 = joint(3).q, qd1 = joint(1).qd, qd2 = joint(2).qd, qd3 = joint(3).qd;
  const auto same = [&](const ex& mine, const ex& printed) {
    return laurent(mine.subs(numbers) - printed, 3).is_zero();
  };
  EXPECT_TRUE(same(d.M(0, 0), (4000 * cos(2 * q2 + q3) + 1066 * cos(2 * (q2 + q3)) + 5833 * cos(2 * q2) +
                               4000 * cos(q3) + 6899) / 4000));
  EXPECT_TRUE(same(d.M(1, 1), (4000 * cos(q3) + 6899) / 2000));
  EXPECT_TRUE(same(d.M(1, 2), (1000 * cos(q3) + 533) / 1000));
  EXPECT_TRUE(same(d.M(2, 2), ex(533) / 1000));
  EXPECT_TRUE(same(d.q[0], -((4000 * qd2 + 2000 * qd3) * qd1 * sin(2 * q2 + q3) +
                             1066 * (qd2 + qd3) * qd1 * sin(2 * (q2 + q3)) +
                             5833 * qd1 * qd2 * sin(2 * q2) + 2000 * qd1 * qd3 * sin(q3)) / 2000));
  // Q(2,1) as printed has 80000 g cos(q2+q3); the derivation (and the
  // listing's Q25, 4 m3 l3 G = 16 G of 8) gives 8000: a printing error.
  const auto q2_printed = [&](int k) {
    return ((4000 * sin(2 * q2 + q3) + 1066 * sin(2 * (q2 + q3)) + 5833 * sin(2 * q2)) * qd1 * qd1 -
            8000 * qd2 * qd3 * sin(q3) - 4000 * qd3 * qd3 * sin(q3) + k * G * cos(q2 + q3) +
            25000 * G * cos(q2)) / 4000;
  };
  EXPECT_TRUE(same(d.q[1], q2_printed(8000)));
  EXPECT_FALSE(same(d.q[1], q2_printed(80000)));
  EXPECT_TRUE(same(d.q[2], ((1000 * sin(2 * q2 + q3) + 533 * sin(2 * (q2 + q3)) + 1000 * sin(q3)) * qd1 * qd1 +
                            2000 * qd2 * qd2 * sin(q3) + 4000 * G * cos(q2 + q3)) / 2000));
}

}  // namespace
}  // namespace clyde::blocks::arm::symbolic
