// The contents-and-split factorisation of coefficient_factor.hpp.
#include "blocks/arm/symbolic/coefficient_factor.hpp"

#include <map>
#include <optional>
#include <vector>

#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Atoms = std::map<ex, int, GiNaC::ex_is_less>;  // base -> integer exponent

struct Term {
  numeric c;
  Atoms atoms;
};

Term split_term(const ex& t) {
  Term out{1, {}};
  auto one = [&](const ex& f) {
    if (GiNaC::is_a<numeric>(f)) {
      out.c *= GiNaC::ex_to<numeric>(f);
    } else if (GiNaC::is_a<GiNaC::power>(f) && !GiNaC::is_a<numeric>(f.op(0)) &&
               GiNaC::is_a<numeric>(f.op(1)) && GiNaC::ex_to<numeric>(f.op(1)).is_integer()) {
      out.atoms[f.op(0)] += GiNaC::ex_to<numeric>(f.op(1)).to_int();
    } else {
      out.atoms[f] += 1;  // a symbol, or sqrt(3) from a twist of pi/6
    }
  };
  if (GiNaC::is_a<GiNaC::mul>(t))
    for (std::size_t i = 0; i < t.nops(); ++i) one(t.op(i));
  else
    one(t);
  return out;
}

ex monomial(const Atoms& a) {
  GiNaC::exvector v;
  v.reserve(a.size());
  for (const auto& [base, k] : a) v.push_back(GiNaC::pow(base, k));
  return GiNaC::mul(v);
}

ex sum(const std::vector<Term>& terms) {
  GiNaC::exvector v;
  v.reserve(terms.size());
  for (const Term& t : terms) v.push_back(t.c * monomial(t.atoms));
  return GiNaC::add(v);
}

bool is_rate(const ex& atom, int joints) {
  for (int i = 1; i <= joints; ++i)
    if (atom.is_equal(joint(i).qd) || atom.is_equal(joint(i).qdd)) return true;
  return false;
}

ex factor_terms(std::vector<Term> terms, int joints);

// terms = sum over classes of P_k(parameters) * V_k(rates), grouping the
// rate monomials whose parameter polynomials are rational multiples of one
// another (one class when the whole is a product); nothing when the terms
// have no rates or no parameters.
std::optional<ex> collect_on_rates(const std::vector<Term>& terms, int joints) {
  std::map<ex, std::vector<Term>, GiNaC::ex_is_less> by_rates;  // rate monomial -> its parameter terms
  bool parameters = false;
  for (const Term& t : terms) {
    Atoms rates, rest;
    for (const auto& [base, k] : t.atoms) (is_rate(base, joints) ? rates : rest)[base] = k;
    parameters = parameters || !rest.empty();
    by_rates[monomial(rates)].push_back({t.c, std::move(rest)});
  }
  if (by_rates.size() < 2 || !parameters) return std::nullopt;
  // Each parameter polynomial scaled so that its least monomial (in
  // GiNaC's order) has coefficient 1: proportional polynomials become
  // the same expression, the key of their class.
  struct Class {
    std::vector<Term> p;
    GiNaC::exvector v;  // r * rate monomial
  };
  std::map<ex, Class, GiNaC::ex_is_less> classes;
  for (auto& [rates, p] : by_rates) {
    std::size_t least = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
      if (GiNaC::ex_is_less()(monomial(p[i].atoms), monomial(p[least].atoms))) least = i;
    const numeric r = p[least].c;
    for (Term& t : p) t.c = t.c / r;
    Class& c = classes[sum(p)];
    if (c.p.empty()) c.p = p;
    c.v.push_back(r * rates);
  }
  GiNaC::exvector out;
  for (auto& [key, c] : classes) {
    std::vector<Term> v;
    for (const ex& t : c.v) v.push_back(split_term(t));
    out.push_back(factor_terms(c.p, joints) * factor_terms(std::move(v), joints));
  }
  return GiNaC::add(out);
}

ex factor_terms(std::vector<Term> terms, int joints) {
  if (terms.size() == 1) return terms[0].c * monomial(terms[0].atoms);
  // Integer content (gcd of numerators over lcm of denominators) and the
  // monomial content (each base to its least exponent over the terms).
  numeric num = 0, den = 1;
  Atoms common = terms[0].atoms;
  for (const Term& t : terms) {
    num = GiNaC::gcd(num, t.c.numer());
    den = GiNaC::lcm(den, t.c.denom());
    for (auto it = common.begin(); it != common.end();) {
      const auto f = t.atoms.find(it->first);
      if (f == t.atoms.end()) {
        it = common.erase(it);
      } else {
        it->second = std::min(it->second, f->second);
        ++it;
      }
    }
  }
  const numeric content = num / den;
  for (Term& t : terms) {
    t.c = t.c / content;
    for (const auto& [base, k] : common)
      if ((t.atoms[base] -= k) == 0) t.atoms.erase(base);
  }
  const ex outside = content * monomial(common);
  if (const auto collected = collect_on_rates(terms, joints)) return outside * *collected;
  return outside * sum(terms);
}

}  // namespace

ex factor_coefficient(const ex& e, int joints) {
  if (!GiNaC::is_a<GiNaC::add>(e)) return e;
  std::vector<Term> terms;
  terms.reserve(e.nops());
  for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(split_term(e.op(i)));
  return factor_terms(std::move(terms), joints);
}

}  // namespace clyde::blocks::arm::symbolic
