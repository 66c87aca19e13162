// The C++ writer of emit_cpp.hpp.
#include "blocks/arm/symbolic/emit_cpp.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "blocks/arm/symbolic/trig_form.hpp"

namespace clyde::blocks::arm::symbolic {

using GiNaC::ex;

namespace {

// The shortest text that reads back as the same double.
std::string literal(const GiNaC::numeric& x) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x.to_double()).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s[0] == '-' ? "(" + s + ")" : s;
}

// A coefficient (numbers, the joint rates, prismatic joints' positions) as
// a C++ expression; integer powers as products.
// The table's symbols in `params` (the block's version) are p[k].
std::string cxx(const ex& e, int n, const std::vector<GiNaC::symbol>& params) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return literal(GiNaC::ex_to<GiNaC::numeric>(e));
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    for (int i = 1; i <= n; ++i) {
      if (e.is_equal(joint(i).qd)) return "qd[" + std::to_string(i - 1) + "]";
      if (e.is_equal(joint(i).q)) return "q[" + std::to_string(i - 1) + "]";
    }
    for (std::size_t k = 0; k < params.size(); ++k)
      if (e.is_equal(params[k])) return "p[" + std::to_string(k) + "]";
    throw std::logic_error("symbol " + GiNaC::ex_to<GiNaC::symbol>(e).get_name() + " left in a numeric arm");
  }
  // Terms and factors sorted by their text: GiNaC's order of them follows
  // run-dependent hashes, and the source must not change from run to run.
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < e.nops(); ++i) parts.push_back(cxx(e.op(i), n, params));
    std::sort(parts.begin(), parts.end());
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? (sum ? " + " : "*") : "") + parts[i];
    return sum ? "(" + s + ")" : s;
  }
  // A symbolic table's coefficients may divide by its symbols: negative
  // integer powers as 1.0/(product).
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer() && !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_zero()) {
    const int p = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int();
    const std::string b = cxx(e.op(0), n, params);
    std::string s = "(" + b;
    for (int k = 1; k < std::abs(p); ++k) s += "*" + b;
    return p > 0 ? s + ")" : "(1.0/" + s + "))";
  }
  std::ostringstream o;
  o << e;
  throw std::logic_error("cannot write " + o.str() + " as C++");
}

// cos and sin of the angles k.q, each defined once, before its first use.
class Angles {
 public:
  explicit Angles(int n) : n_(n) {}

  // The C++ names (or negated names) of cos(k.q) and sin(k.q).
  std::pair<std::string, std::string> of(const std::vector<int>& k) {
    int nonzero = 0, last = -1;
    for (int i = 0; i < n_; ++i)
      if (k[static_cast<std::size_t>(i)] != 0) ++nonzero, last = i;
    if (nonzero == 1 && std::abs(k[static_cast<std::size_t>(last)]) == 1) {
      const std::string i = std::to_string(last + 1);
      used_[last] = true;
      return {"c" + i, k[static_cast<std::size_t>(last)] > 0 ? "s" + i : "(-s" + i + ")"};
    }
    if (const auto it = names_.find(k); it != names_.end()) return it->second;
    // k = k' + sign * e_last: cos(a + b) = ca cb - sa sb, sin(a + b) = sa cb + ca sb.
    std::vector<int> rest(k);
    const int sign = k[static_cast<std::size_t>(last)] > 0 ? 1 : -1;
    rest[static_cast<std::size_t>(last)] -= sign;
    std::vector<int> unit(static_cast<std::size_t>(n_), 0);
    unit[static_cast<std::size_t>(last)] = sign;
    const auto [ca, sa] = of(rest);
    const auto [cb, sb] = of(unit);
    std::string id;
    for (int x : k) id += "_" + (x < 0 ? "m" + std::to_string(-x) : std::to_string(x));
    const std::string c = "c" + id, s = "s" + id;
    body_ << "  [[maybe_unused]] const double " << c << " = " << ca << "*" << cb << " - " << sa << "*" << sb
          << ", " << s << " = " << sa << "*" << cb << " + " << ca << "*" << sb << ";\n";
    return names_[k] = {c, s};
  }

  // The cosines and sines of the joint angles themselves, then the rest.
  void write(std::ostream& out) const {
    for (const auto& [i, u] : used_)
      out << "  [[maybe_unused]] const double c" << i + 1 << " = std::cos(q[" << i << "]), s" << i + 1 << " = std::sin(q[" << i
           << "]);\n";
    out << body_.str();
  }

 private:
  int n_;
  std::map<int, bool> used_;
  std::map<std::vector<int>, std::pair<std::string, std::string>> names_;
  std::ostringstream body_;
};

std::string entry(const ex& e, int n, Angles& angles, const std::vector<GiNaC::symbol>& params = {}) {
  const CompactForm f = compact(e, n);
  if (f.terms.empty()) return "0.0";
  std::string s;
  for (const TrigTerm& t : f.terms) {
    const std::string c = cxx(GiNaC::evalf(t.coeff / f.den), n, params);
    const bool constant = std::all_of(t.k.begin(), t.k.end(), [](int x) { return x == 0; });
    if (!s.empty()) s += "\n      + ";
    if (constant) {
      s += c;
    } else {
      const auto [cos_k, sin_k] = angles.of(t.k);
      s += c + "*" + (t.sine ? sin_k : cos_k);
    }
  }
  return s;
}

bool identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// `s` inside a C++ string literal (the table's path may hold " or \).
std::string quoted(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out;
}

// A symbolic table's M and Q over its symbols p[k] (in the order of
// chain.parameters), for the block, whose parameters they are; the numeric
// function above has the values folded in.
void write_parametric(const SymChain& chain, const Dynamics& d, const std::string& name, std::ostream& out) {
  if (chain.parameters.empty()) return;
  const int n = d.n;
  Angles angles(n);
  std::vector<std::string> m, q;
  for (const ex& e : d.m) m.push_back(entry(e, n, angles, chain.parameters));
  for (const ex& e : d.q) q.push_back(entry(e, n, angles, chain.parameters));
  out << "\n// The same over the table's symbols p[0.." << chain.parameters.size() - 1 << "] (";
  for (std::size_t k = 0; k < chain.parameters.size(); ++k) out << (k ? " " : "") << chain.parameters[k].get_name();
  out << ").\nvoid " << name << "_p(const double* p, const double* q, const double* qd, double* m, double* Q) {\n"
      << "  (void)p;\n  (void)q;\n  (void)qd;\n";
  angles.write(out);
  for (std::size_t i = 0; i < m.size(); ++i) out << "  m[" << i << "] = " << m[i] << ";\n";
  for (std::size_t i = 0; i < q.size(); ++i) out << "  Q[" << i << "] = " << q[i] << ";\n";
  out << "}\n";
}

// The native block: the table's symbols as parameters (their values the
// defaults), states q_i and qd_i, inputs tau_i, and q'' = M^-1 (tau - Q) by
// Cholesky (M is symmetric positive definite for any physical arm).
void write_block(const SymChain& chain, const Dynamics& d, const std::string& name, const std::string& source,
                 const GiNaC::exmap& values, std::ostream& out) {
  const int n = d.n;
  const std::size_t np = chain.parameters.size();
  const std::string cls = name + "_block", N = std::to_string(n);
  out << "\nnamespace {\n\n"
      << "// syst " << lower(name) << ": the arm in " << source << " as a native block.\n"
      << "class " << cls << " final : public clyde::interp::Cloneable<" << cls << "> {\n public:\n"
      << "  " << cls << "() {\n";
  for (std::size_t k = 0; k < np; ++k) {
    const std::string& p = chain.parameters[k].get_name();
    out << "    p_[" << k << "] = declare_parameter({.name = \"" << p << "\", .value = "
        << literal(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(ex(chain.parameters[k]).subs(values))))
        << ", .doc = \"the table's " << p << "\"});\n";
  }
  std::vector<int> units;
  for (int i = 0; i < n; ++i) {
    const bool slide = chain.links[static_cast<std::size_t>(i)].prismatic;
    const std::string k = std::to_string(i + 1), j = std::to_string(i), pos = slide ? "m" : "rad";
    out << "    tau_[" << j << "] = declare_input({.name = \"tau" << k << "\", .unit = \"" << (slide ? "N" : "N m")
        << "\", .value = 0, .doc = \"" << (slide ? "force" : "torque") << " at joint " << k << "\"});\n"
        << "    q_[" << j << "] = declare_state({.name = \"q" << k << "\", .unit = \"" << pos
        << "\", .doc = \"position of joint " << k << "\", .derivative = \"dq" << k << "\"});\n"
        << "    qd_[" << j << "] = declare_state({.name = \"qd" << k << "\", .unit = \"" << pos
        << "/s\", .doc = \"velocity of joint " << k << "\", .derivative = \"dqd" << k << "\"});\n";
  }
  out << "    std::vector<int> rates;\n"
      << "    for (int i = 0; i < " << N << "; ++i) rates.insert(rates.end(), {derivative_of(q_[i]), derivative_of(qd_[i])});\n"
      << "    declare_unit(rates);\n  }\n\n"
      << "  void evaluate(int, clyde::interp::BlockValues& v) override {\n"
      << "    double q[" << N << "], qd[" << N << "], m[" << n * n << "], Q[" << N << "];\n"
      << "    for (int i = 0; i < " << N << "; ++i) q[i] = v.get(q_[i]), qd[i] = v.get(qd_[i]);\n";
  if (np > 0)
    out << "    double p[" << np << "];\n"
        << "    for (int k = 0; k < " << np << "; ++k) p[k] = v.get(p_[k]);\n"
        << "    " << name << "_p(p, q, qd, m, Q);\n";
  else
    out << "    " << name << "(q, qd, m, Q);\n";
  out << "    Eigen::Matrix<double, " << N << ", " << N << "> M;\n"
      << "    Eigen::Matrix<double, " << N << ", 1> rhs;\n"
      << "    for (int i = 0; i < " << N << "; ++i) {\n"
      << "      for (int j = 0; j < " << N << "; ++j) M(i, j) = m[i * " << N << " + j];\n"
      << "      rhs[i] = v.get(tau_[i]) - Q[i];\n    }\n"
      << "    // A mass matrix that is not positive definite (a mass set to 0) has no\n"
      << "    // accelerations: NaN, which the run reports as values no longer finite.\n"
      << "    const Eigen::LLT<Eigen::Matrix<double, " << N << ", " << N << ">> llt(M);\n"
      << "    Eigen::Matrix<double, " << N << ", 1> qdd = llt.solve(rhs);\n"
      << "    if (llt.info() != Eigen::Success) qdd.setConstant(std::numeric_limits<double>::quiet_NaN());\n"
      << "    for (int i = 0; i < " << N << "; ++i) {\n"
      << "      v.set(derivative_of(q_[i]), qd[i]);\n      v.set(derivative_of(qd_[i]), qdd[i]);\n    }\n  }\n\n"
      << " private:\n";
  if (np > 0) out << "  int p_[" << np << "] = {};\n";
  out << "  int tau_[" << N << "] = {}, q_[" << N << "] = {}, qd_[" << N << "] = {};\n};\n\n"
      << "}  // namespace\n\n"
      << "// Makes `syst " << lower(name) << "` available (call once, before the session reads it).\n"
      << "void register_" << name << "_block() {\n"
      << "  clyde::interp::register_block(\n"
      << "      {.name = \"" << lower(name) << "\",\n"
      << "       .summary = \"the arm in " << quoted(source) << " (dyngen's native block)\",\n"
      << "       .make = [](const std::vector<std::string>& args, std::string& error) -> std::unique_ptr<clyde::interp::Block> {\n"
      << "         if (!args.empty()) {\n"
      << "           error = \"" << lower(name) << " takes no arguments; set its parameters with par\";\n"
      << "           return nullptr;\n         }\n"
      << "         return std::make_unique<" << cls << ">();\n       }});\n}\n";
}

}  // namespace

std::string write_cpp(const SymChain& chain, const Dynamics& d, Method method, const std::string& name,
                      const std::string& source, std::ostream& out) {
  if (!identifier(name))
    return "the function is named after the file, and '" + name +
           "' is not a C++ identifier (letters, digits and _, not starting with a digit)";
  std::string missing;
  GiNaC::exmap values;
  for (const GiNaC::symbol& p : chain.parameters) {
    const auto it = chain.values.find(p.get_name());
    if (it == chain.values.end()) missing += (missing.empty() ? "" : ", ") + p.get_name();
    else values[p] = it->second;
  }
  if (!missing.empty())
    return "the table gives no value for " + missing +
           "; C++ source needs a number for each (add a line 'value NAME NUMBER')";
  const int n = d.n;
  Angles angles(n);
  std::vector<std::string> m, q;
  for (const ex& e : d.m) m.push_back(entry(e.subs(values), n, angles));
  for (const ex& e : d.q) q.push_back(entry(e.subs(values), n, angles));
  out << "// tau = M(q) q'' + Q(q, q') of the arm in " << source << ", derived by "
      << (method == Method::NewtonEuler ? "Newton-Euler" : "Lagrange-Euler")
      << "\n// by Clyde's dyngen; regenerate it rather than edit it.\n"
      << "// q, qd: the " << n << " joint positions (rad, or m for a prismatic joint) and rates;\n"
      << "// m: M row-major (" << n * n << " entries); Q: " << n << " entries.\n"
      << "// Then the native block " << lower(name) << " (register_" << name << "_block()).\n"
      << "#include <cmath>\n#include <limits>\n#include <memory>\n#include <string>\n#include <vector>\n\n"
      << "#include <Eigen/Cholesky>\n#include <Eigen/Core>\n\n"
      << "#include \"interpreter/system/block.hpp\"\n\nnamespace clyde_dyngen {\n\n"
      << "void " << name << "(const double* q, const double* qd, double* m, double* Q) {\n"
      << "  (void)q;\n  (void)qd;\n";
  angles.write(out);
  for (std::size_t i = 0; i < m.size(); ++i) out << "  m[" << i << "] = " << m[i] << ";\n";
  for (std::size_t i = 0; i < q.size(); ++i) out << "  Q[" << i << "] = " << q[i] << ";\n";
  out << "}\n";
  write_parametric(chain, d, name, out);
  write_block(chain, d, name, source, values, out);
  out << "\n}  // namespace clyde_dyngen\n";
  return "";
}

}  // namespace clyde::blocks::arm::symbolic
