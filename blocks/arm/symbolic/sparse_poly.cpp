// The sorted-terms polynomials of sparse_poly.hpp.
#include "blocks/arm/symbolic/sparse_poly.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

namespace {

bool positive_integer_power(const ex& e) {
  return GiNaC::is_exactly_a<GiNaC::power>(e) && GiNaC::is_exactly_a<GiNaC::numeric>(e.op(1)) &&
         GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer();
}

bool rational(const ex& e) {
  return GiNaC::is_exactly_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
}

cln::cl_RA to_cl(const GiNaC::numeric& x) { return cln::the<cln::cl_RA>(x.to_cl_N()); }

int compare(const std::uint8_t* a, const std::uint8_t* b, std::size_t w) { return std::memcmp(a, b, w); }

}  // namespace

void Atoms::add(const ex& atom) {
  if (index(atom) >= 0) return;
  index_[atom.gethash()].push_back(static_cast<int>(atoms_.size()));
  atoms_.push_back(atom);
}

int Atoms::index(const ex& atom) const {
  const auto it = index_.find(atom.gethash());
  if (it == index_.end()) return -1;
  for (int i : it->second)
    if (atoms_[static_cast<std::size_t>(i)].is_equal(atom)) return i;
  return -1;
}

void Atoms::collect(const ex& e) {
  if (rational(e)) return;
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i));
  } else if (positive_integer_power(e)) {
    collect(e.op(0));
  } else {
    add(e);
  }
}

Poly Poly::constant(std::size_t width, const cln::cl_RA& c) {
  Poly p(width);
  if (cln::zerop(c)) return p;
  p.e_.assign(width, 0);
  p.c_.push_back(c);
  return p;
}

Poly Poly::variable(std::size_t width, std::size_t atom) {
  Poly p = constant(width, 1);
  p.e_[atom] = 1;
  return p;
}

Poly merge(const Poly& a, const Poly& b, bool subtract) {
  const std::size_t w = std::max(a.w_, b.w_);
  Poly out(w);
  out.e_.reserve((a.size() + b.size()) * w);
  out.c_.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  auto take = [&](const Poly& p, std::size_t t, const cln::cl_RA& c) {
    out.e_.insert(out.e_.end(), p.row(t), p.row(t) + w);
    out.c_.push_back(c);
  };
  while (i < a.size() && j < b.size()) {
    const int cmp = compare(a.row(i), b.row(j), w);
    if (cmp < 0) {
      take(a, i, a.c_[i]);
      ++i;
    } else if (cmp > 0) {
      take(b, j, subtract ? cln::cl_RA(-b.c_[j]) : b.c_[j]);
      ++j;
    } else {
      const cln::cl_RA c = subtract ? a.c_[i] - b.c_[j] : a.c_[i] + b.c_[j];
      if (!cln::zerop(c)) take(a, i, c);
      ++i;
      ++j;
    }
  }
  for (; i < a.size(); ++i) take(a, i, a.c_[i]);
  for (; j < b.size(); ++j) take(b, j, subtract ? cln::cl_RA(-b.c_[j]) : b.c_[j]);
  return out;
}

Poly operator+(const Poly& a, const Poly& b) {
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  return merge(a, b, false);
}

Poly operator-(const Poly& a, const Poly& b) {
  if (b.is_zero()) return a;
  return merge(a, b, true);
}

Poly Poly::operator-() const { return scaled(-1); }

Poly Poly::scaled(const cln::cl_RA& k) const {
  if (cln::zerop(k)) return Poly(w_);
  Poly out = *this;
  for (cln::cl_RA& c : out.c_) c = c * k;
  return out;
}

Poly Poly::shifted(const Poly& b, const std::uint8_t* row, const cln::cl_RA& c) {
  const std::size_t w = b.w_;
  Poly out(w);
  out.e_.resize(b.e_.size());
  out.c_.reserve(b.size());
  unsigned carry = 0;  // an exponent past 255 would wrap: refuse it
  for (std::size_t t = 0; t < b.size(); ++t) {
    const std::uint8_t* from = b.row(t);
    std::uint8_t* to = out.e_.data() + t * w;
    for (std::size_t k = 0; k < w; ++k) {
      const unsigned s = unsigned{from[k]} + row[k];
      to[k] = static_cast<std::uint8_t>(s);
      carry |= s;
    }
    out.c_.push_back(b.c_[t] * c);
  }
  if (carry > 255) throw std::overflow_error("dyngen: an exponent above 255 in the derivation");
  return out;
}

Poly sum(std::vector<Poly> parts, std::size_t width) {
  if (parts.empty()) return Poly(width);
  while (parts.size() > 1) {
    std::vector<Poly> next;
    next.reserve((parts.size() + 1) / 2);
    for (std::size_t t = 0; t + 1 < parts.size(); t += 2) next.push_back(parts[t] + parts[t + 1]);
    if (parts.size() % 2) next.push_back(std::move(parts.back()));
    parts = std::move(next);
  }
  return std::move(parts[0]);
}

Poly operator*(const Poly& x, const Poly& y) {
  const Poly& a = x.size() <= y.size() ? x : y;  // the shorter one's terms shift the longer
  const Poly& b = x.size() <= y.size() ? y : x;
  if (a.is_zero()) return Poly(std::max(x.w_, y.w_));
  std::vector<Poly> parts;
  parts.reserve(a.size());
  for (std::size_t t = 0; t < a.size(); ++t) parts.push_back(Poly::shifted(b, a.row(t), a.c_[t]));
  // Pairwise merges, a balanced tree: each term passes log2(a.size()) merges.
  return sum(std::move(parts), b.w_);
}

Poly Poly::coefficient(std::size_t atom, int k) const {
  // The rows kept all hold k at `atom`: clearing it keeps their order.
  Poly out(w_);
  for (std::size_t t = 0; t < size(); ++t) {
    if (row(t)[atom] != k) continue;
    out.e_.insert(out.e_.end(), row(t), row(t) + w_);
    out.e_[out.e_.size() - w_ + atom] = 0;
    out.c_.push_back(c_[t]);
  }
  return out;
}

Poly Poly::derivative(std::size_t atom) const {
  // The rows kept all hold the atom: lowering its exponent by one keeps
  // their order.
  Poly out(w_);
  for (std::size_t t = 0; t < size(); ++t) {
    const int k = row(t)[atom];
    if (k == 0) continue;
    out.e_.insert(out.e_.end(), row(t), row(t) + w_);
    out.e_[out.e_.size() - w_ + atom] = static_cast<std::uint8_t>(k - 1);
    out.c_.push_back(c_[t] * k);
  }
  return out;
}

Poly Poly::from_terms(std::size_t width, std::vector<std::uint8_t> rows, std::vector<cln::cl_RA> coeffs) {
  std::vector<std::size_t> order(coeffs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::uint8_t* base = rows.data();
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return compare(base + a * width, base + b * width, width) < 0;
  });
  Poly out(width);
  for (std::size_t i = 0; i < order.size();) {
    cln::cl_RA c = coeffs[order[i]];
    std::size_t j = i + 1;
    while (j < order.size() && compare(base + order[i] * width, base + order[j] * width, width) == 0)
      c = c + coeffs[order[j++]];
    if (!cln::zerop(c)) {
      out.e_.insert(out.e_.end(), base + order[i] * width, base + (order[i] + 1) * width);
      out.c_.push_back(c);
    }
    i = j;
  }
  return out;
}

Poly Poly::reduce_sine_squares(const std::vector<std::pair<std::size_t, std::size_t>>& cs) const {
  bool any = false;
  for (std::size_t t = 0; t < size() && !any; ++t)
    for (const auto& [c, s] : cs) any = any || row(t)[s] >= 2;
  if (!any) return *this;
  std::vector<std::uint8_t> rows;
  std::vector<cln::cl_RA> coeffs;
  std::vector<std::uint8_t> cur_rows, next_rows;
  std::vector<cln::cl_RA> cur, next;
  for (std::size_t t = 0; t < size(); ++t) {
    cur_rows.assign(row(t), row(t) + w_);
    cur.assign(1, c_[t]);
    for (const auto& [c, s] : cs) {
      const int b = row(t)[s];
      if (b < 2) continue;
      // s^b = s^(b mod 2) (1 - c^2)^(b/2) = s^(b mod 2) sum_j C(b/2, j) (-1)^j c^(2j)
      const int half = b / 2;
      next_rows.clear();
      next.clear();
      for (std::size_t u = 0; u < cur.size(); ++u) {
        cln::cl_RA binom = 1;
        for (int j = 0; j <= half; ++j) {
          next_rows.insert(next_rows.end(), cur_rows.begin() + static_cast<std::ptrdiff_t>(u * w_),
                           cur_rows.begin() + static_cast<std::ptrdiff_t>((u + 1) * w_));
          std::uint8_t* r = next_rows.data() + next_rows.size() - w_;
          r[s] = static_cast<std::uint8_t>(b % 2);
          r[c] = static_cast<std::uint8_t>(r[c] + 2 * j);
          next.push_back(j % 2 ? cln::cl_RA(-cur[u] * binom) : cln::cl_RA(cur[u] * binom));
          binom = binom * cln::cl_RA(half - j) / cln::cl_RA(j + 1);
        }
      }
      std::swap(cur_rows, next_rows);
      std::swap(cur, next);
    }
    rows.insert(rows.end(), cur_rows.begin(), cur_rows.end());
    coeffs.insert(coeffs.end(), cur.begin(), cur.end());
  }
  return from_terms(w_, std::move(rows), std::move(coeffs));
}

namespace {

// A term of an expanded sum (number times powers of atoms) written into
// `row` and `c` directly; false when one of its factors is not an atom or
// a power of one.
bool monomial_row(const ex& t, const Atoms& atoms, std::uint8_t* row, cln::cl_RA& c) {
  auto one = [&](const ex& f) {
    if (rational(f)) {
      c = c * to_cl(GiNaC::ex_to<GiNaC::numeric>(f));
      return true;
    }
    int k = 1, i = atoms.index(f);
    if (i < 0 && positive_integer_power(f)) {
      k = GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int();
      i = atoms.index(f.op(0));
    }
    if (i < 0 || k + row[i] > 255) return false;
    row[i] = static_cast<std::uint8_t>(row[i] + k);
    return true;
  };
  if (!GiNaC::is_exactly_a<GiNaC::mul>(t)) return one(t);
  for (std::size_t i = 0; i < t.nops(); ++i)
    if (!one(t.op(i))) return false;
  return true;
}

}  // namespace

Poly from_ex(const ex& e, const Atoms& atoms) {
  const std::size_t w = atoms.size();
  if (rational(e)) return Poly::constant(w, to_cl(GiNaC::ex_to<GiNaC::numeric>(e)));
  if (GiNaC::is_exactly_a<GiNaC::add>(e)) {
    // The terms that are monomials straight into rows, the others
    // converted and appended; then sorted once.
    std::vector<std::uint8_t> rows;
    std::vector<cln::cl_RA> coeffs;
    rows.reserve(e.nops() * w);
    coeffs.reserve(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex t = e.op(i);
      rows.resize(rows.size() + w, 0);
      cln::cl_RA c = 1;
      if (monomial_row(t, atoms, rows.data() + rows.size() - w, c)) {
        coeffs.push_back(c);
        continue;
      }
      rows.resize(rows.size() - w);
      const Poly p = from_ex(t, atoms);
      for (std::size_t u = 0; u < p.size(); ++u) {
        rows.insert(rows.end(), p.row(u), p.row(u) + w);
        coeffs.push_back(p.coeff(u));
      }
    }
    return Poly::from_terms(w, std::move(rows), std::move(coeffs));
  }
  if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    Poly p = Poly::constant(w, 1);
    for (std::size_t i = 0; i < e.nops(); ++i) p = p * from_ex(e.op(i), atoms);
    return p;
  }
  if (positive_integer_power(e)) {
    const Poly b = from_ex(e.op(0), atoms);
    Poly p = Poly::constant(w, 1);
    for (int k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int(); k > 0; --k) p = p * b;
    return p;
  }
  const int i = atoms.index(e);
  if (i < 0) throw std::logic_error("dyngen: an atom of the derivation was not registered");
  return Poly::variable(w, static_cast<std::size_t>(i));
}

ex to_ex(const Poly& p, const Atoms& atoms) {
  GiNaC::exvector terms;
  terms.reserve(p.size());
  GiNaC::exvector factors;
  for (std::size_t t = 0; t < p.size(); ++t) {
    factors.clear();
    factors.push_back(GiNaC::numeric(cln::cl_N(p.coeff(t))));
    const std::uint8_t* r = p.row(t);
    for (std::size_t k = 0; k < p.width(); ++k)
      if (r[k]) factors.push_back(r[k] == 1 ? atoms.atom(k) : GiNaC::pow(atoms.atom(k), r[k]));
    terms.push_back(GiNaC::mul(factors));
  }
  return GiNaC::add(terms);
}

}  // namespace clyde::blocks::arm::symbolic
