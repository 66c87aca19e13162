// The writers of emit.hpp.
#include "blocks/arm/symbolic/emit.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace clyde::blocks::arm::symbolic {

namespace {

std::string idx(int i) { return std::to_string(i + 1); }

void entry(std::ostream& out, Style style, const std::string& name, const GiNaC::ex& e, int n) {
  const std::string f = format(compact(e, n), style);
  if (is_latex(style))
    out << name << " &= " << f << " \\\\\n";
  else
    out << name << " = " << f << '\n';
}

}  // namespace

void write_entries(const Dynamics& d, Method method, Style style, std::ostream& out) {
  const int n = d.n;
  const bool le = method == Method::LagrangeEuler;
  auto name2 = [&](const char* m, int i, int j) {
    return is_latex(style) ? std::string(m) + "_{" + idx(i) + idx(j) + "}"
                                 : std::string(m) + "(" + idx(i) + "," + idx(j) + ")";
  };
  auto name1 = [&](const char* m, int i) {
    return is_latex(style) ? std::string(m) + "_{" + idx(i) + "}"
                                 : std::string(m) + "(" + idx(i) + ")";
  };
  if (is_latex(style)) out << "\\begin{align*}\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) entry(out, style, name2(le ? "D" : "M", i, j), d.M(i, j), n);
  if (le) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        entry(out, style, name2("H", i, j), d.h[static_cast<std::size_t>(i * n + j)], n);
    for (int i = 0; i < n; ++i) entry(out, style, name1("C", i), d.c[static_cast<std::size_t>(i)], n);
  }
  for (int i = 0; i < n; ++i) entry(out, style, name1("Q", i), d.q[static_cast<std::size_t>(i)], n);
  if (is_latex(style)) out << "\\end{align*}\n";
}

namespace {

enum class Shape { MQ, Motion };

// q'' = M^-1 (tau - Q) with M^-1 = adj(M) / det(M) in the names of M's
// entries (M symmetric: Mij for i >= j), each cofactor expanded.
void write_inverse_solve(std::ostream& out, int n) {
  GiNaC::matrix m(static_cast<unsigned>(n), static_cast<unsigned>(n));
  std::vector<GiNaC::symbol> names;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      names.emplace_back("M" + idx(i) + idx(j));
      m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = names.back();
      m(static_cast<unsigned>(j), static_cast<unsigned>(i)) = names.back();
    }
  const GiNaC::ex det = m.determinant().expand();
  out << "\" q'' = M^-1 (tau - Q), M^-1 = adj(M) / det(M) (Cramer's rule)\n";
  out << "detM = " << format(compact(det, n), Style::System) << '\n';
  const GiNaC::matrix inverse = m.inverse();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      // adj(M)_ij = det(M) (M^-1)_ij, a polynomial in the entries.
      const GiNaC::ex adj = GiNaC::normal(inverse(static_cast<unsigned>(i), static_cast<unsigned>(j)) * det).expand();
      out << "MM" << idx(i) << idx(j) << " = (" << format(compact(adj, n), Style::System) << ")/detM\n";
    }
  for (int i = 0; i < n; ++i) {
    out << "dthetadot" << idx(i) << " = ";
    for (int j = 0; j < n; ++j)
      out << (j ? " + " : "") << "MM" << idx(std::max(i, j)) << idx(std::min(i, j)) << "*(tau" << idx(j)
          << "-Q" << idx(j) << ")";
    out << '\n';
  }
}

// q'' = M^-1 (tau - Q) by a Cholesky factorisation written out.
void write_cholesky_solve(std::ostream& out, int n) {
  // M = L L' (M is symmetric positive definite), then L y = tau - Q and
  // L' q'' = y; entries of L below the diagonal only.
  out << "\" q'' = M^-1 (tau - Q): M = L L' (Cholesky), L y = tau - Q, L' q'' = y\n";
  auto L = [&](int i, int j) { return "L" + idx(i) + idx(j); };
  auto M = [&](int i, int j) { return "M" + idx(std::max(i, j)) + idx(std::min(i, j)); };
  for (int j = 0; j < n; ++j) {
    out << L(j, j) << " = sqrt(" << M(j, j);
    for (int k = 0; k < j; ++k) out << "-" << L(j, k) << "^2";
    out << ")\n";
    for (int i = j + 1; i < n; ++i) {
      out << L(i, j) << " = (" << M(i, j);
      for (int k = 0; k < j; ++k) out << "-" << L(i, k) << "*" << L(j, k);
      out << ")/" << L(j, j) << '\n';
    }
  }
  for (int i = 0; i < n; ++i) {
    out << 'y' << idx(i) << " = (tau" << idx(i) << "-Q" << idx(i);
    for (int k = 0; k < i; ++k) out << "-" << L(i, k) << "*y" << idx(k);
    out << ")/" << L(i, i) << '\n';
  }
  for (int i = n - 1; i >= 0; --i) {
    out << "dthetadot" << idx(i) << " = (y" << idx(i);
    for (int k = i + 1; k < n; ++k) out << "-" << L(k, i) << "*dthetadot" << idx(k);
    out << ")/" << L(i, i) << '\n';
  }
}

std::string write(const SymChain& chain, const Dynamics& d, Method method, const std::string& name,
                  const std::string& source, std::ostream& out, Shape shape, Solve solve) {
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
      std::vector<std::string> taken = {"theta" + idx(i), "thetadot" + idx(i), "q" + idx(i),
                                        "tau" + idx(i), "dtheta" + idx(i), "dthetadot" + idx(i),
                                        "r" + idx(i), "y" + idx(i)};
      for (int j = 0; j < n; ++j) taken.push_back("l" + idx(i) + idx(j));
      for (int j = 0; j < n; ++j) taken.push_back("m" + idx(i) + idx(j));
      for (int j = 0; j < n; ++j) taken.push_back("mm" + idx(i) + idx(j));
      taken.push_back("detm");
      for (const std::string& t : taken)
        if (low == t)
          return "the table's symbol " + p.get_name() +
                 " is also a name of the system (Clyde's names ignore case); rename it";
    }
  }
  out << "\" tau = M(q) q'' + Q(q, q') of the arm in " << source << ",\n\" derived by "
      << (method == Method::NewtonEuler ? "Newton-Euler" : "Lagrange-Euler")
      << " by Clyde's dyngen; regenerate it rather than edit it.\n";
  out << "\" theta_i: joint i's position (rad, or m for a prismatic joint); thetadot_i its rate.\n";
  out << "CONTINUOUS SYSTEM " << name << "\n";
  if (shape == Shape::MQ) {
    out << "INPUT";
    for (int i = 0; i < n; ++i) out << " theta" << idx(i);
    for (int i = 0; i < n; ++i) out << " thetadot" << idx(i);
    out << "\nOUTPUT";
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) out << " M" << idx(i) << idx(j);
    for (int i = 0; i < n; ++i) out << " Q" << idx(i);
  } else {
    out << "INPUT";
    for (int i = 0; i < n; ++i) out << " tau" << idx(i);
    out << "\nSTATE";
    for (int i = 0; i < n; ++i) out << " theta" << idx(i);
    for (int i = 0; i < n; ++i) out << " thetadot" << idx(i);
    out << "\nDER";
    for (int i = 0; i < n; ++i) out << " dtheta" << idx(i);
    for (int i = 0; i < n; ++i) out << " dthetadot" << idx(i);
    out << "\nOUTPUT";
    for (int i = 0; i < n; ++i) out << " theta" << idx(i);
    for (int i = 0; i < n; ++i) out << " thetadot" << idx(i);
  }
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
  if (shape == Shape::Motion) {
    if (solve == Solve::Inverse)
      write_inverse_solve(out, n);
    else
      write_cholesky_solve(out, n);
    for (int i = 0; i < n; ++i) out << "dtheta" << idx(i) << " = thetadot" << idx(i) << '\n';
    out << "\" the torques' defaults and the initial state\n";
    for (int i = 0; i < n; ++i) out << "tau" << idx(i) << ": 0\n";
  } else {
    out << "\" the inputs' defaults, used while nothing connects them\n";
  }
  for (int i = 0; i < n; ++i) out << "theta" << idx(i) << ": 0\n";
  for (int i = 0; i < n; ++i) out << "thetadot" << idx(i) << ": 0\n";
  out << "END\n";
  return "";
}

}  // namespace

std::string write_system(const SymChain& chain, const Dynamics& d, Method method,
                         const std::string& name, const std::string& source, std::ostream& out) {
  return write(chain, d, method, name, source, out, Shape::MQ, Solve::Cholesky);
}

std::string write_motion_system(const SymChain& chain, const Dynamics& d, Method method,
                                const std::string& name, const std::string& source,
                                std::ostream& out, Solve solve) {
  return write(chain, d, method, name, source, out, Shape::Motion, solve);
}

}  // namespace clyde::blocks::arm::symbolic
