// Sparse polynomials with exact rational coefficients over a fixed set of
// atoms (symbols, and whatever else a table entry holds that is not a sum,
// product or positive integer power: sqrt(3), cos(alpha)), for the
// Newton-Euler recursion of derive.hpp. GiNaC's expand() of a product of
// sums rebuilds and re-sorts the whole expression by hashes each time; here
// a polynomial is its terms sorted by exponent row, so that a product with
// a short factor (a rotation entry, an offset, a mass) is a merge of shifted
// copies and a sum is a merge, with no hashing and no rebuilding.
// Six links with every entry a name: Newton-Euler's derivation 965 ms in
// GiNaC, 49 ms over these (docs/reproduction.md, chapter 2).
#pragma once

#include <cln/rational.h>
#include <ginac/ginac.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace clyde::blocks::arm::symbolic {

// The atoms of one derivation: registered first (all of them, before any
// polynomial is made), then fixed; a polynomial's exponent row has one byte
// per atom.
class Atoms {
 public:
  // Every atom of e (see from_ex).
  void collect(const GiNaC::ex& e);
  void add(const GiNaC::ex& atom);
  int index(const GiNaC::ex& atom) const;  // -1 when not registered
  const GiNaC::ex& atom(std::size_t i) const { return atoms_[i]; }
  std::size_t size() const { return atoms_.size(); }

 private:
  // By GiNaC's hash, then is_equal: a map ordered by ex_is_less compares
  // through dynamic casts, which cost more than the rest of a conversion.
  std::unordered_map<unsigned, std::vector<int>> index_;
  std::vector<GiNaC::ex> atoms_;
};

class Poly {
 public:
  Poly() = default;
  explicit Poly(std::size_t width) : w_(width) {}
  static Poly constant(std::size_t width, const cln::cl_RA& c);
  static Poly variable(std::size_t width, std::size_t atom);

  std::size_t width() const { return w_; }
  std::size_t size() const { return c_.size(); }
  bool is_zero() const { return c_.empty(); }
  const std::uint8_t* row(std::size_t t) const { return e_.data() + t * w_; }
  const cln::cl_RA& coeff(std::size_t t) const { return c_[t]; }

  friend Poly operator+(const Poly& a, const Poly& b);
  friend Poly operator-(const Poly& a, const Poly& b);
  friend Poly operator*(const Poly& a, const Poly& b);
  Poly operator-() const;
  Poly scaled(const cln::cl_RA& k) const;

  // The coefficient of atom^k (k >= 1): the terms of degree exactly k in
  // it, with the atom removed; k = 0 gives the terms free of it.
  Poly coefficient(std::size_t atom, int k) const;
  // d/d atom.
  Poly derivative(std::size_t atom) const;
  // s^2 -> 1 - c^2 for each (c, s) pair until no s is squared: the
  // canonical form of reduce_trig in derive.hpp.
  Poly reduce_sine_squares(const std::vector<std::pair<std::size_t, std::size_t>>& cs) const;

  // Terms in any order, equal rows allowed: sorted and combined here.
  static Poly from_terms(std::size_t width, std::vector<std::uint8_t> rows, std::vector<cln::cl_RA> coeffs);

 private:
  friend Poly merge(const Poly& a, const Poly& b, bool subtract);
  // b times the single term (row, c): b's order is kept.
  static Poly shifted(const Poly& b, const std::uint8_t* row, const cln::cl_RA& c);
  std::size_t w_ = 0;
  std::vector<std::uint8_t> e_;  // size() rows of w_ bytes, strictly increasing (memcmp)
  std::vector<cln::cl_RA> c_;    // nonzero
};

// e (a polynomial in the atoms, rational coefficients) as a Poly; every atom
// of e must be registered in `atoms`.
Poly from_ex(const GiNaC::ex& e, const Atoms& atoms);
// The sum of parts (all of the given width), merged pairwise.
Poly sum(std::vector<Poly> parts, std::size_t width);
// Back to GiNaC, as an expanded sum.
GiNaC::ex to_ex(const Poly& p, const Atoms& atoms);

}  // namespace clyde::blocks::arm::symbolic
