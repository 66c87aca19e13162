#include "blocks/sources/lfsr.hpp"

#include <array>
#include <bit>
#include <stdexcept>

namespace clyde::blocks::sources {
namespace {

// Exponents of p(x)'s terms between x^n and 1, one primitive polynomial per
// order (the maximal-length tap table of Xilinx XAPP 052, as reproduced in
// most LFSR references). tests/blocks/lfsr_test.cpp proves each primitive:
// x^(2^n-1) = 1 mod p and x^((2^n-1)/q) != 1 for every prime q dividing 2^n-1.
struct Taps {
  int n;
  std::array<int, 3> middle;  // 0: unused
};
constexpr std::array<Taps, 31> kTaps = {{
    {2, {1, 0, 0}},   {3, {2, 0, 0}},    {4, {3, 0, 0}},    {5, {3, 0, 0}},
    {6, {5, 0, 0}},   {7, {6, 0, 0}},    {8, {6, 5, 4}},    {9, {5, 0, 0}},
    {10, {7, 0, 0}},  {11, {9, 0, 0}},   {12, {6, 4, 1}},   {13, {4, 3, 1}},
    {14, {5, 3, 1}},  {15, {14, 0, 0}},  {16, {15, 13, 4}}, {17, {14, 0, 0}},
    {18, {11, 0, 0}}, {19, {6, 2, 1}},   {20, {17, 0, 0}},  {21, {19, 0, 0}},
    {22, {21, 0, 0}}, {23, {18, 0, 0}},  {24, {23, 22, 17}}, {25, {22, 0, 0}},
    {26, {6, 2, 1}},  {27, {5, 2, 1}},   {28, {25, 0, 0}},  {29, {27, 0, 0}},
    {30, {6, 4, 1}},  {31, {28, 0, 0}},  {32, {22, 2, 1}},
}};

}  // namespace

uint64_t primitive_polynomial(int n) {
  if (n < kMinLfsrOrder || n > kMaxLfsrOrder) throw std::out_of_range("LFSR order out of range");
  const Taps& t = kTaps[static_cast<size_t>(n - kMinLfsrOrder)];
  uint64_t p = (uint64_t{1} << n) | 1;
  for (int e : t.middle)
    if (e > 0) p |= uint64_t{1} << e;
  return p;
}

uint64_t multiply_mod(uint64_t a, uint64_t b, uint64_t p) {
  const int n = std::bit_width(p) - 1;
  uint64_t r = 0;
  // Horner over b's bits from the top: r = r x + b_i a, reduced each time.
  for (int i = n - 1; i >= 0; --i) {
    r <<= 1;
    if (r >> n & 1) r ^= p;
    if (b >> i & 1) r ^= a;
  }
  return r;
}

uint64_t x_power_mod(uint64_t k, uint64_t p) {
  uint64_t result = 1, base = 2;  // 1 and x (deg p >= 2, so x is reduced)
  while (k) {
    if (k & 1) result = multiply_mod(result, base, p);
    base = multiply_mod(base, base, p);
    k >>= 1;
  }
  return result;
}

}  // namespace clyde::blocks::sources
