// The multiple-angle form of trig_form.hpp.
#include "blocks/arm/symbolic/trig_form.hpp"

#include <map>
#include <numeric>
#include <sstream>

#include "blocks/arm/symbolic/symbolic_table.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

namespace {

const GiNaC::symbol& z(int i) {
  static std::map<int, GiNaC::symbol> zs;
  auto it = zs.find(i);
  if (it == zs.end()) it = zs.emplace(i, GiNaC::symbol("z" + std::to_string(i))).first;
  return it->second;
}

// Split a monomial of the expanded Laurent polynomial into its z exponents
// and the rest.
void split(const ex& term, int n, std::vector<int>& k, ex& rest) {
  k.assign(static_cast<std::size_t>(n), 0);
  rest = 1;
  auto one = [&](const ex& f) {
    for (int i = 1; i <= n; ++i) {
      if (f.is_equal(z(i))) return void(++k[static_cast<std::size_t>(i - 1)]);
      if (GiNaC::is_a<GiNaC::power>(f) && f.op(0).is_equal(z(i))) {
        k[static_cast<std::size_t>(i - 1)] += GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int();
        return;
      }
    }
    rest *= f;
  };
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (std::size_t j = 0; j < term.nops(); ++j) one(term.op(j));
  else
    one(term);
}

// The shorter of the expanded coefficient and its factorisation.
ex shortest(const ex& e) {
  if (e.nops() > 80) return e;  // factoring a long sum costs more than it saves
  const ex f = GiNaC::factor(e);
  std::ostringstream a, b;
  a << e;
  b << f;
  return b.str().size() < a.str().size() ? f : e;
}

ex angle(const std::vector<int>& k) {
  ex s = 0;
  for (std::size_t i = 0; i < k.size(); ++i) s += k[i] * joint(static_cast<int>(i) + 1).q;
  return s;
}

std::string angle_text(const std::vector<int>& k, Style style) {
  int g = 0;
  for (int x : k) g = std::gcd(g, x);
  std::string inner;
  int terms = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const int m = k[i] / g;
    if (m == 0) continue;
    if (m < 0) inner += "-";
    else if (terms) inner += "+";
    const bool latex = style == Style::Latex;
    if (std::abs(m) != 1) inner += std::to_string(std::abs(m)) + (latex ? "" : "*");
    const std::string k1 = std::to_string(i + 1);
    inner += latex ? "\\theta_{" + k1 + "}" : style == Style::System ? "theta" + k1 : "q" + k1;
    ++terms;
  }
  if (g == 1) return inner;
  const std::string gs = std::to_string(g);
  if (style != Style::Latex) return gs + "*" + (terms > 1 ? "(" + inner + ")" : inner);
  return gs + (terms > 1 ? "(" + inner + ")" : inner);
}

// Clyde writes pi as pi; q'_i as \dot\theta_i in LaTeX.
std::string text_of(const ex& e, Style style) {
  std::ostringstream out;
  if (style == Style::Clyde) {
    out << e.subs(GiNaC::Pi == GiNaC::symbol("pi"));
  } else if (style == Style::System) {
    GiNaC::exmap m{{GiNaC::Pi, GiNaC::symbol("pi")}};
    for (int i = 1; i <= 12; ++i) {
      m[joint(i).q] = GiNaC::symbol("theta" + std::to_string(i));
      m[joint(i).qd] = GiNaC::symbol("thetadot" + std::to_string(i));
    }
    out << e.subs(m);
  } else {
    GiNaC::exmap m;
    for (int i = 1; i <= 12; ++i) {
      m[joint(i).q] = GiNaC::symbol("\\theta_{" + std::to_string(i) + "}");
      m[joint(i).qd] = GiNaC::symbol("\\dot\\theta_{" + std::to_string(i) + "}");
    }
    out << GiNaC::latex << e.subs(m);
  }
  return out.str();
}


// cos(k.q) and sin(k.q) as Laurent monomials: e^(i k.q) = prod z_i^k_i.
struct TrigToZ : GiNaC::map_function {
  int n;
  explicit TrigToZ(int joints) : n(joints) {}
  ex operator()(const ex& e) override {
    using namespace GiNaC;
    const bool c = is_ex_the_function(e, cos), s = is_ex_the_function(e, sin);
    if (!c && !s) return e.map(*this);
    const ex arg = e.op(0).expand();
    ex rest = arg, w = 1;
    for (int i = 1; i <= n; ++i) {
      const ex k = arg.coeff(joint(i).q, 1);
      if (!GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_integer())
        return e.map(*this);
      w *= GiNaC::pow(z(i), k);
      rest -= k * joint(i).q;
    }
    rest = rest.expand();
    const ex ep = w * GiNaC::exp(GiNaC::I * rest), em = GiNaC::exp(-GiNaC::I * rest) / w;
    return c ? (ep + em) / 2 : (ep - em) / (2 * GiNaC::I);
  }
};

}  // namespace

ex laurent(const ex& e, int n) {
  GiNaC::exmap to_z;
  for (int i = 1; i <= n; ++i) {
    to_z[joint(i).c] = (z(i) + 1 / z(i)) / 2;
    to_z[joint(i).s] = (z(i) - 1 / z(i)) / (2 * GiNaC::I);
  }
  TrigToZ f(n);
  return f(e.subs(to_z)).expand();
}


CompactForm compact(const ex& e, int n) {
  const ex laurent = symbolic::laurent(e.expand(), n);
  std::map<std::vector<int>, ex> by_k;
  auto add_term = [&](const ex& t) {
    std::vector<int> k;
    ex rest;
    split(t, n, k, rest);
    by_k[k] += rest;
  };
  if (GiNaC::is_a<GiNaC::add>(laurent))
    for (std::size_t j = 0; j < laurent.nops(); ++j) add_term(laurent.op(j));
  else if (!laurent.is_zero())
    add_term(laurent);

  CompactForm out;
  std::vector<TrigTerm> raw;
  for (const auto& [k, ck] : by_k) {
    std::size_t first = 0;
    while (first < k.size() && k[first] == 0) ++first;
    if (first < k.size() && k[first] < 0) continue;  // paired with -k below
    if (first == k.size()) {
      const ex c = ck.expand();
      if (!c.is_zero()) raw.push_back({k, false, c});
      continue;
    }
    std::vector<int> minus(k);
    for (int& x : minus) x = -x;
    const auto it = by_k.find(minus);
    const ex cm = it == by_k.end() ? ex(0) : it->second;
    const ex a = (ck + cm).expand(), b = (GiNaC::I * (ck - cm)).expand();
    if (!a.is_zero()) raw.push_back({k, false, a});
    if (!b.is_zero()) raw.push_back({k, true, b});
  }
  // One integer denominator for the whole entry, as the thesis prints them.
  GiNaC::numeric den = 1;
  for (const TrigTerm& t : raw) {
    const ex c = t.coeff;
    auto each = [&](const ex& term) { den = GiNaC::lcm(den, term.integer_content().denom()); };
    if (GiNaC::is_a<GiNaC::add>(c))
      for (std::size_t j = 0; j < c.nops(); ++j) each(c.op(j));
    else
      each(c);
  }
  out.den = den;
  for (TrigTerm& t : raw) {
    t.coeff = shortest((t.coeff * den).expand());
    out.terms.push_back(std::move(t));
  }
  // Highest multiple angles first, the constant last (the thesis's order).
  std::stable_sort(out.terms.begin(), out.terms.end(), [](const TrigTerm& a, const TrigTerm& b) {
    int sa = 0, sb = 0;
    for (int x : a.k) sa += std::abs(x);
    for (int x : b.k) sb += std::abs(x);
    return sa > sb;
  });
  return out;
}

ex to_ex(const CompactForm& f) {
  ex s = 0;
  for (const TrigTerm& t : f.terms) {
    const ex a = angle(t.k);
    s += t.coeff * (a.is_zero() ? ex(1) : t.sine ? GiNaC::sin(a) : GiNaC::cos(a));
  }
  return s / f.den;
}

std::string format(const CompactForm& f, Style style) {
  if (f.terms.empty()) return "0";
  std::string s;
  for (const TrigTerm& t : f.terms) {
    const bool constant = std::all_of(t.k.begin(), t.k.end(), [](int x) { return x == 0; });
    std::string c = text_of(t.coeff, style);
    std::string piece;
    if (constant) {
      piece = c;
    } else {
      const bool latex = style == Style::Latex;
      const std::string fn = !latex ? (t.sine ? "sin" : "cos") : (t.sine ? "\\sin" : "\\cos");
      const std::string arg = angle_text(t.k, style);
      const std::string trig = !latex || arg.find_first_of("+-(") != std::string::npos
                                   ? fn + "(" + arg + ")"
                                   : fn + " " + arg;
      const bool sum = GiNaC::is_a<GiNaC::add>(t.coeff);
      if (t.coeff.is_equal(1)) piece = trig;
      else if (t.coeff.is_equal(-1)) piece = "-" + trig;
      else if (sum) piece = "(" + c + ")" + (latex ? " " : "*") + trig;
      else piece = c + (latex ? " " : "*") + trig;
    }
    if (!s.empty() && piece[0] != '-') s += "+";
    s += piece;
  }
  if (f.den == 1) return s;
  std::ostringstream d;
  d << f.den;
  if (style == Style::Latex) return "\\frac{" + s + "}{" + d.str() + "}";
  return (f.terms.size() > 1 || s.find_first_of("+-", 1) != std::string::npos ? "(" + s + ")" : s) +
         "/" + d.str();
}

int operation_count(const std::string& t) {
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '*' || c == '/' || c == '^' || c == '(') ++n;  // '(' after a name is a call
    if ((c == '+' || c == '-') && i > 0 && t[i - 1] != '(' && t[i - 1] != '^') ++n;
  }
  // Grouping parentheses are not operations: subtract those not after a name.
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] == '(' && (i == 0 || !std::isalnum(static_cast<unsigned char>(t[i - 1])))) --n;
  return n;
}

}  // namespace clyde::blocks::arm::symbolic
