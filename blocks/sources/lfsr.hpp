// A maximal-length linear-feedback shift register of order 2..32 in Galois
// form: its register is a polynomial over GF(2) of degree < n, each step
// multiplies it by x modulo a primitive polynomial p of degree n, so that
// every nonzero register comes back after exactly 2^n - 1 steps and the
// output bit (the register's top coefficient) is an m-sequence. Jumping k
// steps is one multiplication by x^k mod p (square and multiply), so a run
// that starts late or resumes costs O(n^2 log k), not k steps.
#pragma once

#include <cstdint>

namespace clyde::blocks::sources {

inline constexpr int kMinLfsrOrder = 2;
inline constexpr int kMaxLfsrOrder = 32;

// The primitive polynomial of order n used by `prbs` (bit i of the result is
// the coefficient of x^i, x^n included): p(x) = x^n + ... + 1.
uint64_t primitive_polynomial(int n);

// a(x) b(x) mod p(x), for a, b of degree < n = deg p.
uint64_t multiply_mod(uint64_t a, uint64_t b, uint64_t p);

// x^k mod p(x).
uint64_t x_power_mod(uint64_t k, uint64_t p);

class Lfsr {
 public:
  explicit Lfsr(int order) : n_(order), p_(primitive_polynomial(order)) {}
  int order() const { return n_; }
  uint64_t period() const { return (uint64_t{1} << n_) - 1; }
  uint64_t polynomial() const { return p_; }

  // One step: the register times x mod p.
  uint64_t step(uint64_t reg) const {
    reg <<= 1;
    if (reg >> n_ & 1) reg ^= p_;
    return reg;
  }
  // k steps at once.
  uint64_t jump(uint64_t reg, uint64_t k) const { return multiply_mod(reg, x_power_mod(k % period(), p_), p_); }
  // The output bit of a register: its coefficient of x^(n-1).
  int bit(uint64_t reg) const { return static_cast<int>(reg >> (n_ - 1) & 1); }

 private:
  int n_;
  uint64_t p_;
};

}  // namespace clyde::blocks::sources
