// The monomial rewrite of multiple_angles.hpp.
#include "blocks/arm/symbolic/multiple_angles.hpp"

#include <unordered_map>

#include "blocks/arm/symbolic/sparse_poly.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// c^a s^b = i^-b * sum over k of r_k z^k, z = e^(i q): from
// (z + 1/z)^a (z - 1/z)^b / (2^(a+b) i^b), r_k = 2^-(a+b) * sum of
// C(a,j) C(b,l) (-1)^(b-l) over 2j - a + 2l - b = k.
using Series = std::vector<std::pair<int, cln::cl_RA>>;

const Series& series(int a, int b) {
  static std::map<std::pair<int, int>, Series> cache;
  const auto key = std::make_pair(a, b);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  std::map<int, numeric> r;
  const numeric scale = GiNaC::ex_to<numeric>(GiNaC::pow(ex(2), -(a + b)));
  for (int j = 0; j <= a; ++j)
    for (int l = 0; l <= b; ++l) {
      const numeric sign = (b - l) % 2 ? -1 : 1;
      r[2 * j - a + 2 * l - b] += scale * GiNaC::binomial(numeric(a), numeric(j)) *
                                  GiNaC::binomial(numeric(b), numeric(l)) * sign;
    }
  Series s;
  for (const auto& [k, x] : r)
    if (!x.is_zero()) s.emplace_back(k, cln::the<cln::cl_RA>(x.to_cl_N()));
  return cache[key] = s;
}

// The cosine and sine coefficients of one k, as terms of polynomials in
// the atoms other than c_i, s_i (rows with the c_i, s_i bytes zero).
struct Collected {
  std::vector<std::uint8_t> cos_rows, sin_rows;
  std::vector<cln::cl_RA> cos, sin;
};

struct KHash {
  std::size_t operator()(const std::vector<int>& k) const {
    std::size_t h = 0;
    for (int x : k) h = h * 31 + static_cast<std::size_t>(x + 1024);
    return h;
  }
};
using ByK = std::unordered_map<std::vector<int>, Collected, KHash>;

struct Rewrite {
  int n;
  std::size_t w;
  std::vector<int> a, b;      // exponents of c_i, s_i in the current term
  const std::uint8_t* rest;  // its row, c_i and s_i cleared
  std::vector<int> k;
  ByK* out;

  // The products of the joints' series from joint i on, k's first nonzero
  // entry kept positive (`started`: an earlier entry is nonzero already).
  void expand(int i, bool started, const cln::cl_RA& r, int sine_power) {
    if (i == n) {
      // C_k = rest r i^-B; the real form of C_k z^k + conj(C_k) z^-k is
      // 2 Re C_k cos(k.q) - 2 Im C_k sin(k.q) (Re C_0 alone for k = 0).
      const int quarter = sine_power % 4;  // i^-B: 1, -i, -1, i
      const cln::cl_RA twice = started ? 2 : 1;
      if (quarter % 2 == 0) {
        Collected& c = (*out)[k];
        c.cos_rows.insert(c.cos_rows.end(), rest, rest + w);
        c.cos.push_back(quarter == 0 ? cln::cl_RA(twice * r) : cln::cl_RA(-twice * r));
      } else if (started) {
        Collected& c = (*out)[k];
        c.sin_rows.insert(c.sin_rows.end(), rest, rest + w);
        c.sin.push_back(quarter == 1 ? cln::cl_RA(twice * r) : cln::cl_RA(-twice * r));
      }
      return;
    }
    const auto u = static_cast<std::size_t>(i);
    for (const auto& [ki, ri] : series(a[u], b[u])) {
      if (!started && ki < 0) continue;
      k[u] = ki;
      expand(i + 1, started || ki > 0, r * ri, sine_power + b[u]);
    }
    k[u] = 0;
  }
};

// An atom that holds a joint's angle other than as c_i or s_i (cos q_1 as a
// function, c_1^-1): the monomial rewrite does not apply.
bool holds_joint(const ex& atom, int n) {
  if (GiNaC::is_a<GiNaC::symbol>(atom)) return false;  // q_i of a prismatic joint is a length
  for (int i = 1; i <= n; ++i) {
    const JointSymbols& js = joint(i);
    if (atom.has(js.c) || atom.has(js.s) || atom.has(js.q)) return true;
  }
  using namespace GiNaC;  // is_ex_the_function names the function unqualified
  return is_ex_the_function(atom, cos) || is_ex_the_function(atom, sin);
}

}  // namespace

std::optional<std::map<std::vector<int>, AngleCoefficients>> multiple_angles(const ex& e, int n) {
  Atoms atoms;
  for (int i = 1; i <= n; ++i) {
    atoms.add(joint(i).c);
    atoms.add(joint(i).s);
  }
  atoms.collect(e);
  const auto joint_atoms = static_cast<std::size_t>(2 * n);
  for (std::size_t i = joint_atoms; i < atoms.size(); ++i)
    if (holds_joint(atoms.atom(i), n)) return std::nullopt;
  const Poly p = from_ex(e, atoms);
  const std::size_t w = atoms.size();
  ByK by_k;
  Rewrite rw{n, w, std::vector<int>(static_cast<std::size_t>(n)), std::vector<int>(static_cast<std::size_t>(n)),
             nullptr, std::vector<int>(static_cast<std::size_t>(n), 0), &by_k};
  std::vector<std::uint8_t> rest(w);
  for (std::size_t t = 0; t < p.size(); ++t) {
    std::copy(p.row(t), p.row(t) + w, rest.begin());
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      rw.a[i] = rest[2 * i];
      rw.b[i] = rest[2 * i + 1];
      rest[2 * i] = rest[2 * i + 1] = 0;
    }
    rw.rest = rest.data();
    rw.expand(0, false, p.coeff(t), 0);
  }
  std::map<std::vector<int>, AngleCoefficients> out;
  for (auto& [key, c] : by_k) {
    const Poly pc = Poly::from_terms(w, std::move(c.cos_rows), std::move(c.cos));
    const Poly ps = Poly::from_terms(w, std::move(c.sin_rows), std::move(c.sin));
    if (pc.is_zero() && ps.is_zero()) continue;
    out.emplace(key, AngleCoefficients{to_ex(pc, atoms), to_ex(ps, atoms)});
  }
  return out;
}

}  // namespace clyde::blocks::arm::symbolic
