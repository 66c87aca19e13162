// Numbers as text: shortest round trip, N significant digits as printf's
// %.Ng (what the messages printed with an ostream of precision N before),
// 17 digits for files; '.' decimals and unsigned "nan" always.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {
namespace {

constexpr double kSamples[] = {0.0,     -0.0,    0.1,     1.0 / 3,   -2.5,     1e-8,
                               1e20,    123456789012.0, 6.02214076e23, 5e-324,
                               std::numbers::pi, -1e-300, 1.7976931348623157e308};

std::string printf_g(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

TEST(NumberFormat, ShortestReadsBackTheSameDouble) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-8), "1e-08");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(-0.0), "-0");
  for (double x : kSamples) EXPECT_EQ(std::strtod(format_number(x).c_str(), nullptr), x) << format_number(x);
}

TEST(NumberFormat, SignificantDigitsAreThoseOfPrintf) {
  EXPECT_EQ(format_number(std::numbers::pi, 10), "3.141592654");
  EXPECT_EQ(format_number(1e20, 10), "1e+20");
  EXPECT_EQ(format_number(0.000123456, 4), "0.0001235");
  for (int digits : {1, 4, 6, 10, 15, 17})
    for (double x : kSamples) EXPECT_EQ(format_number(x, digits), printf_g(x, digits)) << x;
}

TEST(NumberFormat, FullIsSeventeenDigits) {
  EXPECT_EQ(format_full(0.1), "0.10000000000000001");
  EXPECT_EQ(format_full(0.5), "0.5");
  for (double x : kSamples) EXPECT_EQ(format_full(x), printf_g(x, 17));
}

TEST(NumberFormat, NonFiniteValuesHaveOneSpelling) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {nan, -nan, std::sqrt(-1.0)}) {
    EXPECT_EQ(format_number(x), "nan");
    EXPECT_EQ(format_number(x, 10), "nan");
    EXPECT_EQ(format_full(x), "nan");
  }
  EXPECT_EQ(format_number(inf), "inf");
  EXPECT_EQ(format_number(-inf, 6), "-inf");
  EXPECT_EQ(format_full(-inf), "-inf");
}

}  // namespace
}  // namespace clyde::interp
