// The sorted-terms polynomials of blocks/arm/symbolic/sparse_poly.hpp that
// the Newton-Euler recursion and the multiple-angle rewrite run on: their
// arithmetic against GiNaC's expand() on the same expressions.
#include <gtest/gtest.h>

#include "blocks/arm/symbolic/sparse_poly.hpp"

namespace clyde::blocks::arm::symbolic {
namespace {

using GiNaC::ex;

struct Fixture {
  GiNaC::symbol x{"x"}, y{"y"}, c{"c"}, s{"s"};
  Atoms atoms;
  Fixture() {
    for (const ex& a : {ex(x), ex(y), ex(c), ex(s)}) atoms.add(a);
  }
  Poly of(const ex& e) const { return from_ex(e, atoms); }
  ex back(const Poly& p) const { return to_ex(p, atoms); }
};

TEST(SparsePoly, ArithmeticAgreesWithGinacExpand) {
  Fixture f;
  const ex a = 3 * f.x * f.x - f.y / 2 + 1, b = f.x - 2 * f.y * f.c + GiNaC::numeric(1, 3);
  EXPECT_TRUE((f.back(f.of(a) * f.of(b)) - (a * b).expand()).expand().is_zero());
  EXPECT_TRUE((f.back(f.of(a) + f.of(b)) - (a + b)).expand().is_zero());
  EXPECT_TRUE((f.back(f.of(a) - f.of(b)) - (a - b)).expand().is_zero());
  EXPECT_TRUE((f.back(f.of(a).scaled(cln::cl_RA(-7))) - (-7 * a).expand()).expand().is_zero());
  // Cancellation leaves no zero terms behind.
  EXPECT_TRUE((f.of(a) - f.of(a)).is_zero());
  EXPECT_EQ((f.of(pow(f.x + f.y, 2)) - f.of(f.x * f.x + f.y * f.y)).size(), 1u);
}

TEST(SparsePoly, TermsOfAnUnexpandedSumAreCombined) {
  Fixture f;
  // (x+y)^2 - x^2 - 2xy - y^2 as GiNaC holds it unexpanded: 0 once converted.
  const ex e = GiNaC::pow(f.x + f.y, 2) - f.x * f.x - 2 * f.x * f.y - f.y * f.y;
  EXPECT_TRUE(f.of(e).is_zero());
}

TEST(SparsePoly, CoefficientOfAPowerOfAnAtom) {
  Fixture f;
  const ex e = (f.x * f.x * f.y + 3 * f.x * f.x - f.x + 5 * f.y).expand();
  const std::size_t x = static_cast<std::size_t>(f.atoms.index(f.x));
  EXPECT_TRUE((f.back(f.of(e).coefficient(x, 2)) - (f.y + 3)).expand().is_zero());
  EXPECT_TRUE((f.back(f.of(e).coefficient(x, 1)) - (-1)).expand().is_zero());
  EXPECT_TRUE((f.back(f.of(e).coefficient(x, 0)) - 5 * f.y).expand().is_zero());
}

TEST(SparsePoly, SineSquaresBecomeOneMinusCosineSquares) {
  Fixture f;
  const std::vector<std::pair<std::size_t, std::size_t>> cs{
      {static_cast<std::size_t>(f.atoms.index(f.c)), static_cast<std::size_t>(f.atoms.index(f.s))}};
  // x s^5 + c^2 s^2 + s = x s (1 - c^2)^2 + c^2 (1 - c^2) + s.
  const ex e = f.x * pow(f.s, 5) + f.c * f.c * f.s * f.s + f.s;
  const ex want = (f.x * f.s * pow(1 - f.c * f.c, 2) + f.c * f.c * (1 - f.c * f.c) + f.s).expand();
  EXPECT_TRUE((f.back(f.of(e).reduce_sine_squares(cs)) - want).expand().is_zero());
  // c^2 + s^2 reduces to exactly 1.
  const Poly one = f.of(f.c * f.c + f.s * f.s).reduce_sine_squares(cs);
  EXPECT_TRUE((f.back(one) - 1).expand().is_zero());
  EXPECT_EQ(one.size(), 1u);
}

TEST(SparsePoly, AtomsOtherThanSymbolsStayWhole) {
  Fixture f;
  f.atoms.collect(GiNaC::sqrt(ex(3)) * f.x + GiNaC::cos(f.y));
  const ex e = (GiNaC::sqrt(ex(3)) * f.x + GiNaC::cos(f.y)) * (GiNaC::sqrt(ex(3)) - f.x);
  EXPECT_TRUE((f.back(f.of(e)) - e.expand()).expand().is_zero());
}

}  // namespace
}  // namespace clyde::blocks::arm::symbolic
