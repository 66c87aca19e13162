// dyngen's arguments: which table, which derivation, which output.
#include "blocks/arm/symbolic/dyngen_tool.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/emit.hpp"
#include "blocks/arm/symbolic/emit_cpp.hpp"
#include "blocks/arm/symbolic/ritz_emit.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "blocks/arm/table_lines.hpp"

namespace clyde::blocks::arm::symbolic {

namespace {

struct Word {
  std::string text;
  std::size_t col;
};

// The arguments split as a table's columns, with 0-based columns for ToolError.
std::vector<Word> words(std::string_view s) {
  std::vector<Word> out;
  for (const table::Token& t : table::split_columns(s))
    out.push_back({std::string(t.text), static_cast<std::size_t>(t.col - 1)});
  return out;
}

interp::ToolError at(const Word& w, std::string message) {
  return {std::move(message), w.col, w.text.size()};
}

std::optional<interp::ToolError> run(std::string_view args, std::ostream& out) {
  const std::vector<Word> w = words(args);
  if (w.empty())
    return interp::ToolError{"expected an arm table file: dyngen FILE [ne|le] [text|latex|system FILE.t|motion FILE.t [cholesky|inverse]|cpp FILE.cpp]",
                             args.size(), 1};
  std::size_t k = 1;
  Method method = Method::NewtonEuler;
  // `dyngen ritz N [horizontal]`: thesis section 4.4's flexible link instead
  // of a table (ritz_derive.hpp), by Lagrange-Euler only, as the thesis did.
  const bool ritz = w[0].text == "ritz";
  int ritz_n = 0;
  RitzGravity ritz_gravity = RitzGravity::AlongX0;
  if (ritz) {
    if (k >= w.size())
      return interp::ToolError{"expected the number of coordinates after 'ritz' (2 to 12): dyngen ritz N", args.size(), 1};
    const std::string& t = w[k].text;
    const bool digits = !t.empty() && t.size() <= 2 &&
                        std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    ritz_n = digits ? std::stoi(t) : 0;
    if (ritz_n < 2 || ritz_n > 12)
      return at(w[k], "expected the number of coordinates, theta and q2..qN, from 2 to 12, found '" + t + "'");
    ++k;
    if (k < w.size() && w[k].text == "horizontal") {
      ritz_gravity = RitzGravity::AlongMinusY0;
      ++k;
    }
    method = Method::LagrangeEuler;
    if (k < w.size() && w[k].text == "le") ++k;
    else if (k < w.size() && w[k].text == "ne")
      return at(w[k], "the Ritz link is derived by Lagrange-Euler only (from its energies)");
  }
  if (!ritz && k < w.size() && (w[k].text == "ne" || w[k].text == "le")) {
    method = w[k].text == "ne" ? Method::NewtonEuler : Method::LagrangeEuler;
    ++k;
  }
  enum class Output { Text, Latex, System, Motion, Cpp } output = Output::Text;
  std::string target;
  Solve solve = Solve::Cholesky;
  size_t solve_word = 0;
  if (k < w.size()) {
    const std::string& o = w[k].text;
    if (o == "text") output = Output::Text;
    else if (o == "latex") output = Output::Latex;
    else if (o == "system") output = Output::System;
    else if (o == "motion") output = Output::Motion;
    else if (o == "cpp") output = Output::Cpp;
    else
      return at(w[k], "expected ne, le, text, latex, system FILE.t, motion FILE.t or cpp FILE.cpp, found '" +
                          o + "'");
    ++k;
    if (ritz && output == Output::Cpp) return at(w[k - 1], "dyngen ritz writes text, latex, system or motion");
    if (output == Output::System || output == Output::Motion) {
      if (k >= w.size())
        return interp::ToolError{"expected the system file to write after '" + o + "'", args.size(), 1};
      target = w[k++].text;
      if (std::filesystem::path(target).extension() != ".t")
        return at(w[k - 1], "a system file's name ends in .t, as in arm2.t");
      if (output == Output::Motion && k < w.size() && (w[k].text == "cholesky" || w[k].text == "inverse")) {
        solve = w[k].text == "inverse" ? Solve::Inverse : Solve::Cholesky;
        solve_word = k++;
      }
    } else if (output == Output::Cpp) {
      if (k >= w.size())
        return interp::ToolError{"expected the C++ file to write after 'cpp'", args.size(), 1};
      target = w[k++].text;
      if (std::filesystem::path(target).extension() != ".cpp")
        return at(w[k - 1], "a C++ file's name ends in .cpp, as in arm2.cpp");
      const std::string stem = std::filesystem::path(target).stem().string();
      const bool identifier = !stem.empty() && !std::isdigit(static_cast<unsigned char>(stem[0])) &&
                              std::all_of(stem.begin(), stem.end(), [](char c) {
                                return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                              });
      if (!identifier)
        return at(w[k - 1], "the function is named after the file, and '" + stem +
                                "' is not a C++ identifier (letters, digits and _, not starting with a digit)");
    }
  }
  if (k < w.size()) return at(w[k], "unexpected '" + w[k].text + "'");

  SymTable table;
  std::string source = w[0].text;
  Dynamics d;
  if (ritz) {
    table.chain = ritz_parameters();
    d = ritz_as_dynamics(derive_ritz(ritz_n, ritz_gravity));
    source = "thesis section 4.4 (Ritz-Kantorovitch link, n = " + std::to_string(ritz_n) +
             (ritz_gravity == RitzGravity::AlongX0 ? ", gravity along +X0" : ", gravity along -Y0") + ")";
  } else {
    table = read_sym_table(w[0].text);
    if (!table.ok()) {
      std::string all;
      for (const std::string& e : table.errors) all += (all.empty() ? "" : "\n") + e;
      return at(w[0], all);
    }
    d = derive(table.chain, method);
  }
  if (output == Output::Cpp) {
    std::ostringstream text;
    const std::string name = std::filesystem::path(target).stem().string();
    const std::string problem = write_cpp(table.chain, d, method, name, w[0].text, text);
    if (!problem.empty()) return at(w[0], problem);
    std::ofstream file(target, std::ios::binary);
    if (!(file << text.str())) return at(w[k - 1], "cannot write '" + target + "'");
    out << "wrote " << target << ": void clyde_dyngen::" << name
        << "(const double* q, const double* qd, double* m, double* Q), " << d.n << " joints\n";
    return std::nullopt;
  }
  if (solve == Solve::Inverse && d.n > kMaxInverseJoints)
    return at(w[solve_word], "a symbolic inverse of M is written for up to " + std::to_string(kMaxInverseJoints) +
                                 " coordinates (its cofactors grow as (n-1)!), not " + std::to_string(d.n) +
                                 "; cholesky solves any size");
  if (output == Output::System || output == Output::Motion) {
    std::ostringstream text;
    const std::string name = std::filesystem::path(target).stem().string();
    const std::string problem =
        output == Output::System ? write_system(table.chain, d, method, name, source, text)
                                 : write_motion_system(table.chain, d, method, name, source, text, solve);
    if (!problem.empty()) return at(w[0], problem);
    std::ofstream file(target, std::ios::binary);
    if (!(file << text.str()))
      return at(w[k - 1], "cannot write '" + target + "'");
    out << "wrote " << target << ": CONTINUOUS SYSTEM " << name << ", " << d.n
        << (ritz ? " coordinates, " : " joints, ");
    if (output == Output::System)
      out << "outputs M11..M" << d.n << d.n << " and Q1..Q" << d.n << '\n';
    else
      out << "states theta1..theta" << d.n << " and thetadot1..thetadot" << d.n << ", inputs tau1..tau"
          << d.n << '\n';
    return std::nullopt;
  }
  // The Ritz link's coordinates are q_k in LaTeX too: past q1 they are
  // deflections, which \theta_k would call angles.
  const Style latex = ritz ? Style::LatexQ : Style::Latex;
  write_entries(d, method, output == Output::Latex ? latex : Style::Clyde, out);
  return std::nullopt;
}

}  // namespace

interp::ToolType dyngen_tool() {
  return {.name = "dyngen",
          .usage = "dyngen FILE [ne|le] [text|latex|system FILE.t|motion FILE.t [cholesky|inverse]|cpp FILE.cpp] | "
                   "dyngen ritz N [horizontal] [text|latex|system FILE.t|motion FILE.t [cholesky|inverse]]",
          .summary = "derive an arm's M(q) and Q(q, q') symbolically from a table whose entries may "
                     "be names, or the Ritz-Kantorovitch flexible link of order N",
          .run = &run};
}

}  // namespace clyde::blocks::arm::symbolic
