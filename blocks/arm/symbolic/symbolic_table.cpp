// Reading symbolic arm tables: the numeric table's line format
// (dh_table.hpp, read by table_lines.hpp's LineReader) with every column an
// exact expression over names (grammar in table_expression.hpp).
#include "blocks/arm/symbolic/symbolic_table.hpp"

#include "blocks/arm/table_expression.hpp"
#include "blocks/arm/table_lines.hpp"

#include <cctype>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

const JointSymbols& joint(int i) {
  static std::map<int, JointSymbols> table;
  auto it = table.find(i);
  if (it == table.end()) {
    const std::string k = std::to_string(i);
    it = table
             .emplace(i, JointSymbols{GiNaC::symbol("q" + k), GiNaC::symbol("qd" + k),
                                      GiNaC::symbol("qdd" + k), GiNaC::symbol("c" + k),
                                      GiNaC::symbol("s" + k)})
             .first;
  }
  return it->second;
}

double to_double(const ex& e) {
  const ex v = GiNaC::evalf(e);
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    std::ostringstream s;
    s << "the expression " << e << " is not a real number";
    throw std::domain_error(s.str());
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

namespace {

using table::Token;

bool reserved(const std::string& name) {
  if (name == "pi" || name == "t") return true;
  for (const char* p : {"qdd", "qd", "q"}) {
    const std::size_t n = std::strlen(p);
    if (name.size() > n && name.compare(0, n, p) == 0 &&
        name.find_first_not_of("0123456789", n) == std::string::npos)
      return true;
  }
  return false;
}

// The leaves of a symbolic column (grammar in table_expression.hpp): exact
// decimal numbers, pi, names (symbols, created in `symbols` when new and
// listed in `order`) and the calls sin, cos and sqrt.
struct SymbolicLeaves {
  using Parser = table::Expression<ex, SymbolicLeaves>;
  static constexpr const char* kExpected = "a number or a name";
  static constexpr bool kSpacingHint = false;

  std::map<std::string, GiNaC::symbol>& symbols;
  std::vector<GiNaC::symbol>& order;

  ex power(const ex& x, const ex& y) { return GiNaC::pow(x, y); }
  const char* division_error(const ex& y) { return y.is_zero() ? "division by zero" : nullptr; }

  // A decimal number as an exact rational: 0.3 is 3/10, 2e-3 is 1/500.
  static ex number(Parser& p) {
    const std::string_view s = p.text();
    const auto digit = [&] { return p.pos < s.size() && std::isdigit(static_cast<unsigned char>(s[p.pos])); };
    GiNaC::numeric mant = 0, scale = 1;
    bool digits = false;
    while (digit()) {
      mant = mant * 10 + (s[p.pos++] - '0');
      digits = true;
    }
    if (p.at('.')) {
      ++p.pos;
      while (digit()) {
        mant = mant * 10 + (s[p.pos++] - '0');
        scale = scale * 10;
        digits = true;
      }
    }
    if (!digits) {
      p.fail("expected a number, found '" + p.rest() + "'");
      return 0;
    }
    if (p.at('e') || p.at('E')) {
      const std::size_t save = p.pos++;
      int sign = 1;
      if (p.at('-') || p.at('+')) sign = s[p.pos++] == '-' ? -1 : 1;
      int e = 0;
      bool any = false;
      while (digit() && e < 400) {
        e = e * 10 + (s[p.pos++] - '0');
        any = true;
      }
      if (!any) {
        p.pos = save;
        p.fail("expected the exponent's digits");
        return 0;
      }
      const GiNaC::numeric power = GiNaC::numeric(10).power(e);
      return sign > 0 ? ex(mant * power / scale) : ex(mant / (scale * power));
    }
    return mant / scale;
  }

  std::optional<ex> leaf(Parser& p) {
    const std::string_view s = p.text();
    const char c = s[p.pos];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number(p);
    if (!std::isalpha(static_cast<unsigned char>(c)) && c != '_') return std::nullopt;
    const std::size_t b = p.pos;
    while (p.pos < s.size() &&
           (std::isalnum(static_cast<unsigned char>(s[p.pos])) || s[p.pos] == '_'))
      ++p.pos;
    const std::string name(s.substr(b, p.pos - b));
    if (p.at('(')) {
      if (name != "sin" && name != "cos" && name != "sqrt") {
        p.pos = b;
        p.fail("unknown function '" + name + "'; a table knows sin, cos and sqrt");
        return ex(0);
      }
      ++p.pos;
      const ex x = p.sum();
      if (!p.failed() && !p.at(')')) p.fail("expected ')' to close " + name + "(");
      if (p.failed()) return ex(0);
      ++p.pos;
      return name == "sin" ? GiNaC::sin(x) : name == "cos" ? GiNaC::cos(x) : GiNaC::sqrt(x);
    }
    if (name == "pi") return ex(GiNaC::Pi);
    if (reserved(name)) {
      p.pos = b;
      p.fail("'" + name + "' is a joint variable or the time; name the parameter otherwise");
      return ex(0);
    }
    auto it = symbols.find(name);
    if (it == symbols.end()) {
      it = symbols.emplace(name, GiNaC::symbol(name)).first;
      order.push_back(it->second);
    }
    return ex(it->second);
  }
};

// One column's expression, or nullopt with the message and its offset.
std::optional<ex> parse(std::string_view text, std::map<std::string, GiNaC::symbol>& symbols,
                        std::vector<GiNaC::symbol>& order, std::string& error,
                        std::size_t& offset) {
  SymbolicLeaves leaves{symbols, order};
  SymbolicLeaves::Parser p(text, leaves);
  std::optional<ex> x = p.run();
  if (!x) {
    error = p.error();
    offset = p.error_offset();
  }
  return x;
}

class Reader : table::LineReader {
 public:
  using LineReader::LineReader;

  SymTable run(std::string_view text) {
    read_lines(text);
    require_joints(out_.chain.links.size());
    for (const auto& [name, value] : out_.chain.values)
      if (!symbols_.count(name) || !is_used(name))
        error_at(value_line_[name], 1,
                 "value given for '" + name + "', which no entry of the table uses");
    out_.errors = std::move(errors());
    return std::move(out_);
  }

 private:
  bool is_used(const std::string& name) const { return used_.count(name) > 0; }

  std::optional<ex> value(const Token& t, std::string_view name, bool count_use = true) {
    std::string err;
    std::size_t off = 0;
    const std::size_t before = order_.size();
    const auto x = parse(t.text, symbols_, order_, err, off);
    if (!x) {
      error(t.col + static_cast<int>(off), err + " (in '" + std::string(name) + "')");
      return std::nullopt;
    }
    if (count_use) {
      for (std::size_t k = before; k < order_.size(); ++k) out_.chain.parameters.push_back(order_[k]);
      for (const auto& [n, s] : symbols_)
        if (x->has(s)) used_.insert(n);
    }
    return x;
  }

  std::optional<ex> column(const std::vector<Token>& t, std::size_t k, std::string_view name) {
    if (k >= t.size()) {
      error(end_col(), "expected a value for '" + std::string(name) + "', found the end of the line");
      return std::nullopt;
    }
    return value(t[k], name);
  }

  void read_line(const std::vector<Token>& t) override {
    const std::string_view head = t[0].text;
    if (head == "R" || head == "P") return read_joint(t);
    if (head == "gravity") return read_vector(t, out_.chain.gravity);
    if (head == "end_point") return read_vector(t, out_.chain.end_point);
    if (head == "end_mass") {
      if (!once(t[0])) return;
      if (auto x = column(t, 1, "end_mass")) out_.chain.end_mass = *x;
      return no_more(t, 2);
    }
    if (head == "value") return read_value(t);
    error(t[0].col, "unknown line '" + std::string(head) +
                        "'; a line starts with R, P, gravity, end_point, end_mass or value");
  }

  void no_more(const std::vector<Token>& t, std::size_t k) {
    if (k < t.size()) error(t[k].col, "unexpected '" + std::string(t[k].text) + "'");
  }

  void read_vector(const std::vector<Token>& t, Vec3& out) {
    if (!once(t[0])) return;
    const std::string name(t[0].text);
    Vec3 v;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto x = column(t, k + 1, name + " " + "xyz"[k]);
      if (!x) return;
      v[k] = *x;
    }
    out = v;
    no_more(t, 4);
  }

  void read_value(const std::vector<Token>& t) {
    if (t.size() < 3) {
      error(end_col(), "expected 'value NAME NUMBER'");
      return;
    }
    const std::string name(t[1].text);
    if (!std::isalpha(static_cast<unsigned char>(name[0])) || reserved(name) ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
            std::string::npos) {
      error(t[1].col, "'" + name + "' is not a parameter's name");
      return;
    }
    if (out_.chain.values.count(name)) {
      error(t[1].col, "a value for '" + name + "' is given twice (first on line " +
                          std::to_string(value_line_[name]) + ")");
      return;
    }
    std::map<std::string, GiNaC::symbol> none;
    std::vector<GiNaC::symbol> none_order;
    std::string err;
    std::size_t off = 0;
    const auto x = parse(t[2].text, none, none_order, err, off);
    if (!x) {
      error(t[2].col + static_cast<int>(off), err);
      return;
    }
    if (!none_order.empty()) {
      error(t[2].col, "a value is a number; '" + std::string(t[2].text) + "' names a symbol");
      return;
    }
    out_.chain.values[name] = *x;
    value_line_[name] = line();
    no_more(t, 3);
  }

  void read_joint(const std::vector<Token>& t) {
    ex x[table::kLinkColumns.size()];
    for (std::size_t k = 0; k < table::kLinkColumns.size(); ++k) {
      const auto v = column(t, k + 1, table::kLinkColumns[k]);
      if (!v) return;
      x[k] = *v;
    }
    SymLink l;
    l.prismatic = t[0].text == "P";
    l.a = x[0];
    l.alpha = x[1];
    l.d = x[2];
    l.theta = x[3];
    l.mass = x[4];
    l.com = {x[5], x[6], x[7]};
    l.inertia = {Vec3{x[8], 0, 0}, Vec3{0, x[9], 0}, Vec3{0, 0, x[10]}};
    if (GiNaC::is_a<GiNaC::numeric>(l.mass) && GiNaC::ex_to<GiNaC::numeric>(l.mass).is_negative()) {
      error(t[5].col, "link " + std::to_string(out_.chain.links.size() + 1) +
                          ": the mass is negative; a mass cannot be negative");
      return;
    }
    std::size_t k = table::kAfterLink;
    if (table::products_follow(t)) {
      ex p[3];
      for (std::size_t j = 0; j < 3; ++j) {
        const auto v = column(t, k + j, table::kProductColumns[j]);
        if (!v) return;
        p[j] = *v;
      }
      l.inertia[0][1] = l.inertia[1][0] = p[0];
      l.inertia[0][2] = l.inertia[2][0] = p[1];
      l.inertia[1][2] = l.inertia[2][1] = p[2];
      k += 3;
    }
    for (; k < t.size(); ++k) {
      const auto setting = joint_setting(t[k]);
      if (!setting) return;
      const std::string_view tok = t[k].text;
      const std::size_t eq = tok.find('=');
      const auto v = value({tok.substr(eq + 1), t[k].col + static_cast<int>(eq) + 1},
                           table::kJointSettings[*setting]);
      if (!v) return;
      ex* target[4] = {&l.friction, &l.spring, &l.rest, &l.damper};
      *target[*setting] = *v;
    }
    out_.chain.links.push_back(l);
  }

  SymTable out_;
  std::map<std::string, int> value_line_;
  std::map<std::string, GiNaC::symbol> symbols_;
  std::vector<GiNaC::symbol> order_;
  std::set<std::string> used_;
};

}  // namespace

GiNaC::ex parse_expression(std::string_view text, std::map<std::string, GiNaC::symbol>& symbols) {
  std::vector<GiNaC::symbol> order;
  std::string err;
  std::size_t off = 0;
  const auto x = parse(text, symbols, order, err, off);
  if (!x) throw std::invalid_argument(std::to_string(off + 1) + ": " + err);
  return *x;
}

SymTable parse_sym_table(std::string_view text, std::string_view file_name) {
  return Reader(file_name).run(text);
}

SymTable read_sym_table(const std::string& path) {
  return table::read_table<SymTable>(path, parse_sym_table);
}

}  // namespace clyde::blocks::arm::symbolic
