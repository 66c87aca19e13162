// The writers of emit.hpp.
#include "blocks/arm/symbolic/emit.hpp"

#include <cctype>
#include <sstream>

namespace clyde::blocks::arm::symbolic {

namespace {

std::string idx(int i) { return std::to_string(i + 1); }

void entry(std::ostream& out, Style style, const std::string& name, const GiNaC::ex& e, int n) {
  const std::string f = format(compact(e, n), style);
  if (style == Style::Latex)
    out << name << " &= " << f << " \\\\\n";
  else
    out << name << " = " << f << '\n';
}

}  // namespace

void write_entries(const Dynamics& d, Method method, Style style, std::ostream& out) {
  const int n = d.n;
  const bool le = method == Method::LagrangeEuler;
  auto name2 = [&](const char* m, int i, int j) {
    return style == Style::Latex ? std::string(m) + "_{" + idx(i) + idx(j) + "}"
                                 : std::string(m) + "(" + idx(i) + "," + idx(j) + ")";
  };
  auto name1 = [&](const char* m, int i) {
    return style == Style::Latex ? std::string(m) + "_{" + idx(i) + "}"
                                 : std::string(m) + "(" + idx(i) + ")";
  };
  if (style == Style::Latex) out << "\\begin{align*}\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) entry(out, style, name2(le ? "D" : "M", i, j), d.M(i, j), n);
  if (le) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        entry(out, style, name2("H", i, j), d.h[static_cast<std::size_t>(i * n + j)], n);
    for (int i = 0; i < n; ++i) entry(out, style, name1("C", i), d.c[static_cast<std::size_t>(i)], n);
  }
  for (int i = 0; i < n; ++i) entry(out, style, name1("Q", i), d.q[static_cast<std::size_t>(i)], n);
  if (style == Style::Latex) out << "\\end{align*}\n";
}

std::string write_system(const SymChain& chain, const Dynamics& d, Method method,
                         const std::string& name, const std::string& source, std::ostream& out) {
  std::string missing;
  for (const GiNaC::symbol& p : chain.parameters)
    if (!chain.values.count(p.get_name())) missing += (missing.empty() ? "" : ", ") + p.get_name();
  if (!missing.empty())
    return "the table gives no value for " + missing +
           "; a system needs one for each (add a line 'value NAME NUMBER')";
  const int n = d.n;
  // Clyde's names ignore case: a table symbol may not be an input or output.
  for (const GiNaC::symbol& p : chain.parameters) {
    std::string low = p.get_name();
    for (char& ch : low) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    for (int i = 0; i < n; ++i) {
      std::vector<std::string> taken = {"theta" + idx(i), "thetadot" + idx(i), "q" + idx(i)};
      for (int j = 0; j < n; ++j) taken.push_back("m" + idx(i) + idx(j));
      for (const std::string& t : taken)
        if (low == t)
          return "the table's symbol " + p.get_name() +
                 " is also a name of the system (Clyde's names ignore case); rename it";
    }
  }
  out << "\" tau = M(q) q'' + Q(q, q') of the arm in " << source << ",\n\" derived by "
      << (method == Method::NewtonEuler ? "Newton-Euler" : "Lagrange-Euler")
      << " by Clyde's dyngen; regenerate it rather than edit it.\n";
  out << "\" Inputs: the joint positions theta_i (rad, or m for a prismatic joint) and rates.\n";
  out << "CONTINUOUS SYSTEM " << name << "\nINPUT";
  for (int i = 0; i < n; ++i) out << " theta" << idx(i);
  for (int i = 0; i < n; ++i) out << " thetadot" << idx(i);
  out << "\nOUTPUT";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out << " M" << idx(i) << idx(j);
  for (int i = 0; i < n; ++i) out << " Q" << idx(i);
  out << "\nTIME t\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      out << 'M' << idx(i) << idx(j) << " = " << format(compact(d.M(i, j), n), Style::System) << '\n';
  for (int i = 0; i < n; ++i)
    out << 'Q' << idx(i) << " = "
        << format(compact(d.q[static_cast<std::size_t>(i)], n), Style::System) << '\n';
  for (const GiNaC::symbol& p : chain.parameters) {
    std::ostringstream v;
    v << chain.values.at(p.get_name()).subs(GiNaC::Pi == GiNaC::symbol("pi"));
    out << p.get_name() << ": " << v.str() << '\n';
  }
  out << "\" the inputs' defaults, used while nothing connects them\n";
  for (int i = 0; i < n; ++i) out << "theta" << idx(i) << ": 0\n";
  for (int i = 0; i < n; ++i) out << "thetadot" << idx(i) << ": 0\n";
  out << "END\n";
  return "";
}

}  // namespace clyde::blocks::arm::symbolic
