// The multiple-angle form of trig_form.hpp.
#include "blocks/arm/symbolic/trig_form.hpp"

#include <cctype>
#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "blocks/arm/symbolic/coefficient_factor.hpp"
#include "blocks/arm/symbolic/multiple_angles.hpp"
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

std::string text_of(const ex& e, Style style);

// The shorter of the expanded coefficient and its factorisation
// (coefficient_factor.hpp: the contents and the parameters-times-rates
// split, canonical because each factor is primitive and the printer fixes
// the factors' signs).
ex shortest(const ex& e, int joints) {
  const ex f = factor_coefficient(e, joints);
  if (f.is_equal(e)) return e;  // nothing factored: no texts to compare
  return text_of(f, Style::Clyde).size() < text_of(e, Style::Clyde).size() ? f : e;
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
    const bool latex = is_latex(style);
    if (std::abs(m) != 1) inner += std::to_string(std::abs(m)) + (latex ? "" : "*");
    const std::string k1 = std::to_string(i + 1);
    inner += style == Style::Latex    ? "\\theta_{" + k1 + "}"
             : style == Style::LatexQ ? "q_{" + k1 + "}"
             : style == Style::System ? "theta" + k1
                                      : "q" + k1;
    ++terms;
  }
  if (g == 1) return inner;
  const std::string gs = std::to_string(g);
  if (!is_latex(style)) return gs + "*" + (terms > 1 ? "(" + inner + ")" : inner);
  return gs + (terms > 1 ? "(" + inner + ")" : inner);
}

// Writing expressions in an order of our own: GiNaC orders the terms of
// sums and products by hashes that change from run to run (they depend on
// addresses), so its printer would write the same entry differently each
// time. Terms are sorted by their text without sign, factors numbers first
// and then by text; a factored sum whose first term is negative is negated
// (the sign goes to the coefficient), so the text is a function of the
// expression alone.
class Printer {
 public:
  explicit Printer(Style style) : style_(style) {}

  std::string operator()(const ex& e) const { return text(e); }

 private:
  bool latex() const { return is_latex(style_); }

  std::string name(const GiNaC::symbol& s) const {
    const std::string n = s.get_name();
    for (int i = 1; i <= 12; ++i) {
      const std::string k = std::to_string(i);
      if (s.is_equal(joint(i).q))
        return style_ == Style::Latex    ? "\\theta_{" + k + "}"
               : style_ == Style::LatexQ ? "q_{" + k + "}"
               : style_ == Style::System ? "theta" + k
                                         : n;
      if (s.is_equal(joint(i).qd))
        return style_ == Style::Latex    ? "\\dot\\theta_{" + k + "}"
               : style_ == Style::LatexQ ? "\\dot{q}_{" + k + "}"
               : style_ == Style::System ? "thetadot" + k
                                         : n;
    }
    if (!latex()) return n;
    std::size_t k = 0;  // l2, I3X are l_{2}, I_{3X}: letters, then the subscript
    while (k < n.size() && std::isalpha(static_cast<unsigned char>(n[k]))) ++k;
    if (k == 0 || k == n.size()) return n;
    return n.substr(0, k) + "_{" + n.substr(k) + "}";
  }

  std::string number(const GiNaC::numeric& x) const {
    std::ostringstream o;
    if (latex() && !x.is_integer()) {
      o << "\\frac{" << x.numer() << "}{" << x.denom() << "}";
      return o.str();
    }
    o << x;
    return o.str();
  }

  static bool negative(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      const ex c = e.op(e.nops() - 1);
      return GiNaC::is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative();
    }
    return false;
  }

  // A sum's terms, each as (negative, text of its magnitude), sorted.
  std::vector<std::pair<bool, std::string>> terms(const ex& e) const {
    std::vector<std::pair<bool, std::string>> out;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex t = e.op(i);
      bool neg = negative(t);
      std::string magnitude = text(neg ? ex(-t) : t);
      // A product whose sign is inside a factor ((2*a-b)*c printed as
      // -(b-2*a)*c) is negative all the same: which factor carries the
      // sign depends on GiNaC's run-dependent order, the text must not.
      if (!magnitude.empty() && magnitude[0] == '-') {
        neg = !neg;
        magnitude.erase(0, 1);
      }
      out.emplace_back(neg, std::move(magnitude));
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
      return std::make_pair(a.second.size(), a.second) > std::make_pair(b.second.size(), b.second);
    });
    return out;
  }

  std::string sum(const std::vector<std::pair<bool, std::string>>& t) const {
    std::string s;
    for (std::size_t i = 0; i < t.size(); ++i) s += (t[i].first ? "-" : i ? "+" : "") + t[i].second;
    return s;
  }

  std::string factor_text(const ex& f) const {
    const std::string t = text(f);
    if (GiNaC::is_a<GiNaC::add>(f)) return latex() ? "\\left(" + t + "\\right)" : "(" + t + ")";
    return t;
  }

  std::string product(const ex& e) const {
    GiNaC::numeric c = 1;
    std::vector<std::string> num, den;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      ex f = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        c *= GiNaC::ex_to<GiNaC::numeric>(f);
        continue;
      }
      if (GiNaC::is_a<GiNaC::add>(f)) {
        const auto t = terms(f);
        if (!t.empty() && t[0].first) {  // lead with a positive term
          f = -f;
          c = -c;
        }
      }
      if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
          GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative())
        den.push_back(factor_text(GiNaC::pow(f.op(0), -f.op(1))));
      else
        num.push_back(factor_text(f));
    }
    std::sort(num.begin(), num.end());
    std::sort(den.begin(), den.end());
    const std::string times = latex() ? " " : "*";
    std::string s;
    if (c.is_negative()) s = "-";
    const GiNaC::numeric a = abs(c);
    if (a != 1 || num.empty()) s += number(a.numer()) ;
    for (const std::string& n : num) s += (s.empty() || s == "-" ? "" : times) + n;
    GiNaC::numeric d = a.denom();
    if (d != 1 || !den.empty()) {
      std::string below = d != 1 ? number(d) : "";
      for (const std::string& n : den) below += (below.empty() ? "" : times) + n;
      if (latex()) return "\\frac{" + s + "}{" + below + "}";
      s += "/" + (den.size() + (d != 1) > 1 ? "(" + below + ")" : below);
    }
    return s;
  }

  std::string text(const ex& e) const {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return number(GiNaC::ex_to<GiNaC::numeric>(e));
    if (GiNaC::is_a<GiNaC::symbol>(e)) return name(GiNaC::ex_to<GiNaC::symbol>(e));
    if (GiNaC::is_a<GiNaC::constant>(e)) return latex() ? "\\pi" : "pi";
    if (GiNaC::is_a<GiNaC::add>(e)) return sum(terms(e));
    if (GiNaC::is_a<GiNaC::mul>(e)) return product(e);
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex b = e.op(0), x = e.op(1);
      if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_negative())
        return product(GiNaC::mul(e, 1).hold());
      if (x.is_equal(GiNaC::numeric(1, 2)))
        return latex() ? "\\sqrt{" + text(b) + "}" : "sqrt(" + text(b) + ")";
      const bool wrap = !GiNaC::is_a<GiNaC::symbol>(b) && !(GiNaC::is_a<GiNaC::numeric>(b) &&
                                                           GiNaC::ex_to<GiNaC::numeric>(b).is_pos_integer());
      const std::string base = wrap ? (latex() ? "\\left(" + text(b) + "\\right)" : "(" + text(b) + ")")
                                    : text(b);
      const std::string ex_text = text(x);
      if (latex()) return base + "^{" + ex_text + "}";
      return base + "^" + (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer()
                               ? ex_text
                               : "(" + ex_text + ")");
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      const std::string fn = GiNaC::ex_to<GiNaC::function>(e).get_name();
      std::string args;
      for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? "," : "") + text(e.op(i));
      return latex() ? "\\" + fn + "\\left(" + args + "\\right)" : fn + "(" + args + ")";
    }
    std::ostringstream o;  // nothing else arises in a derivation
    o << e;
    return o.str();
  }

  Style style_;
};

std::string text_of(const ex& e, Style style) { return Printer(style)(e); }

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


namespace {

// The multiple-angle terms through the Laurent polynomial: for expressions
// that hold cos or sin of combinations of the q_i already.
std::vector<TrigTerm> terms_by_laurent(const ex& e, int n) {
  const ex laurent = symbolic::laurent(e, n);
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
  return raw;
}

}  // namespace

CompactForm compact(const ex& e, int n) {
  const ex expanded = e.expand();
  std::vector<TrigTerm> raw;
  if (const auto by_k = multiple_angles(expanded, n)) {
    for (const auto& [k, c] : *by_k) {
      if (!c.cos.is_zero()) raw.push_back({k, false, c.cos});
      if (!c.sin.is_zero()) raw.push_back({k, true, c.sin});
    }
  } else {
    raw = terms_by_laurent(expanded, n);
  }
  CompactForm out;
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
    t.coeff = shortest((t.coeff * den).expand(), n);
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
      const bool latex = is_latex(style);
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
  if (is_latex(style)) return "\\frac{" + s + "}{" + d.str() + "}";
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
