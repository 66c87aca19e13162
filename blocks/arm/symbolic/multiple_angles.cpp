// The monomial rewrite of multiple_angles.hpp.
#include "blocks/arm/symbolic/multiple_angles.hpp"

#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// c^a s^b = i^-b * sum over k of r_k z^k, z = e^(i q): from
// (z + 1/z)^a (z - 1/z)^b / (2^(a+b) i^b), r_k = 2^-(a+b) * sum of
// C(a,j) C(b,l) (-1)^(b-l) over 2j - a + 2l - b = k.
using Series = std::vector<std::pair<int, numeric>>;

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
    if (!x.is_zero()) s.emplace_back(k, x);
  return cache[key] = s;
}

struct Monomial {
  std::vector<int> a, b;  // exponents of c_i, s_i
  ex rest = 1;
};

bool split(const ex& term, int n, Monomial& m) {
  m.a.assign(static_cast<std::size_t>(n), 0);
  m.b.assign(static_cast<std::size_t>(n), 0);
  GiNaC::exvector rest;
  auto one = [&](const ex& f) {
    const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
    for (int i = 1; i <= n; ++i) {
      const bool c = base.is_equal(joint(i).c), s = base.is_equal(joint(i).s);
      if (!c && !s) continue;
      const ex x = GiNaC::is_a<GiNaC::power>(f) ? f.op(1) : ex(1);
      if (!GiNaC::is_a<numeric>(x) || !GiNaC::ex_to<numeric>(x).is_pos_integer()) return false;
      (c ? m.a : m.b)[static_cast<std::size_t>(i - 1)] += GiNaC::ex_to<numeric>(x).to_int();
      return true;
    }
    {
      using namespace GiNaC;  // is_ex_the_function names the function unqualified
      if (is_ex_the_function(f, cos) || is_ex_the_function(f, sin)) return false;
    }
    rest.push_back(f);
    return true;
  };
  bool ok = true;
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (std::size_t j = 0; j < term.nops(); ++j) ok = one(term.op(j)) && ok;
  else
    ok = one(term);
  m.rest = GiNaC::mul(rest);
  return ok;
}

struct Sums {
  GiNaC::exvector cos, sin;
};

// The products of the joints' series from joint i on, k's first nonzero
// entry kept positive (`started`: an earlier entry is nonzero already).
void expand(const Monomial& m, int i, bool started, std::vector<int>& k, const numeric& r, int sine_power,
            std::map<std::vector<int>, Sums>& out) {
  const auto n = static_cast<int>(m.a.size());
  if (i == n) {
    // C_k = rest r i^-B; the real form of C_k z^k + conj(C_k) z^-k is
    // 2 Re C_k cos(k.q) - 2 Im C_k sin(k.q) (Re C_0 alone for k = 0).
    const int quarter = sine_power % 4;  // i^-B: 1, -i, -1, i
    const numeric twice = started ? 2 : 1;
    Sums& s = out[k];
    if (quarter % 2 == 0) {
      s.cos.push_back(m.rest * (twice * r * (quarter == 0 ? 1 : -1)));
    } else if (started) {
      s.sin.push_back(m.rest * (twice * r * (quarter == 1 ? 1 : -1)));
    }
    return;
  }
  const auto u = static_cast<std::size_t>(i);
  for (const auto& [ki, ri] : series(m.a[u], m.b[u])) {
    if (!started && ki < 0) continue;
    k[u] = ki;
    expand(m, i + 1, started || ki > 0, k, r * ri, sine_power + m.b[u], out);
  }
  k[u] = 0;
}

}  // namespace

std::optional<std::map<std::vector<int>, AngleCoefficients>> multiple_angles(const ex& e, int n) {
  std::map<std::vector<int>, Sums> sums;
  std::vector<int> k(static_cast<std::size_t>(n), 0);
  auto add_term = [&](const ex& t) {
    Monomial m;
    if (!split(t, n, m)) return false;
    expand(m, 0, false, k, 1, 0, sums);
    return true;
  };
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t j = 0; j < e.nops(); ++j)
      if (!add_term(e.op(j))) return std::nullopt;
  } else if (!e.is_zero() && !add_term(e)) {
    return std::nullopt;
  }
  std::map<std::vector<int>, AngleCoefficients> out;
  for (auto& [key, s] : sums) {
    AngleCoefficients c{ex(GiNaC::add(s.cos)).expand(), ex(GiNaC::add(s.sin)).expand()};
    if (!c.cos.is_zero() || !c.sin.is_zero()) out.emplace(key, std::move(c));
  }
  return out;
}

}  // namespace clyde::blocks::arm::symbolic
