// Reading and writing arm tables (format in dh_table.hpp): the leaves of the
// constant expressions (grammar in table_expression.hpp) and the mapping of
// columns to Link fields, on the shared line reader (table_lines.hpp).
#include "blocks/arm/dh_table.hpp"

#include "blocks/arm/table_expression.hpp"
#include "blocks/arm/table_lines.hpp"

#include "interpreter/text/number_format.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <sstream>

namespace clyde::blocks::arm {

namespace {

// --- expressions ---------------------------------------------------------------

// The leaves of a numeric column (grammar in table_expression.hpp): decimal
// numbers and pi.
struct NumericLeaves {
  using Parser = table::Expression<double, NumericLeaves>;
  static constexpr const char* kExpected = "a number";
  static constexpr bool kSpacingHint = true;

  std::optional<double> leaf(Parser& p) {
    const std::string_view s = p.text();
    if (s.substr(p.pos, 2) == "pi" &&
        (p.pos + 2 == s.size() || !std::isalnum(static_cast<unsigned char>(s[p.pos + 2])))) {
      p.pos += 2;
      return std::numbers::pi;
    }
    const char ch = s[p.pos];
    if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
      double x = 0;
      const auto [end, ec] = std::from_chars(s.data() + p.pos, s.data() + s.size(), x);
      if (ec == std::errc()) {
        p.pos = static_cast<std::size_t>(end - s.data());
        return x;
      }
      if (ec == std::errc::result_out_of_range)
        p.fail("the number '" + p.rest() + "'" + p.subject() + " is out of range");
    }
    return std::nullopt;
  }
  double power(double x, double y) { return std::pow(x, y); }
  // 1/0 is inf, which the reader reports as not finite.
  const char* division_error(double) { return nullptr; }
};

// --- the reader ------------------------------------------------------------------

using table::Token;

class Reader : table::LineReader {
 public:
  using LineReader::LineReader;

  DhTable run(std::string_view text) {
    read_lines(text);
    require_joints(out_.chain.links.size());
    out_.errors = std::move(errors());
    return std::move(out_);
  }

 private:
  // The value of the expression `text`, which starts at column col, as field
  // `name`.
  std::optional<double> value(std::string_view text, int col, std::string_view name) {
    NumericLeaves leaves;
    NumericLeaves::Parser e(text, leaves, " for '" + std::string(name) + "'");
    const std::optional<double> x = e.run();
    if (!x) {
      error(col + static_cast<int>(e.error_offset()), e.error());
      return std::nullopt;
    }
    if (!std::isfinite(*x)) {
      error(col, "the value for '" + std::string(name) + "' is not a finite number ('" +
                            std::string(text) + "')");
      return std::nullopt;
    }
    return x;
  }

  // Column k of the line as field `name`, or an error at the line's end.
  std::optional<double> column(const std::vector<Token>& t, std::size_t k, std::string_view name,
                               const char* hint = "") {
    if (k >= t.size()) {
      error(end_col(), "expected a number for '" + std::string(name) +
                                 "', found the end of the line" + hint);
      return std::nullopt;
    }
    return value(t[k].text, t[k].col, name);
  }

  void read_line(const std::vector<Token>& t) override {
    const std::string_view head = t[0].text;
    if (head == "R" || head == "P") return read_joint(t);
    if (head == "gravity") return read_vector(t, "gravity", out_.chain.gravity);
    if (head == "end_point")
      return read_vector(t, "end_point", out_.chain.end_point);
    if (head == "end_mass") return read_end_mass(t);
    if (head.size() == 1)
      error(t[0].col, "unknown joint type '" + std::string(head) +
                                 "'; a joint is R (revolute) or P (prismatic)");
    else
      error(t[0].col, "unknown setting '" + std::string(head) +
                                 "'; a line starts with R, P, gravity, end_point or end_mass");
  }

  bool no_more(const std::vector<Token>& t, std::size_t k, std::string_view what) {
    if (k < t.size()) {
      error(t[k].col, "unexpected '" + std::string(t[k].text) + "' after " +
                                 std::string(what));
      return false;
    }
    return true;
  }

  void read_vector(const std::vector<Token>& t, const char* name, Eigen::Vector3d& out) {
    if (!once(t[0])) return;
    Eigen::Vector3d v;
    const char* axes[3] = {" x", " y", " z"};
    for (int k = 0; k < 3; ++k) {
      const auto x = column(t, static_cast<std::size_t>(k) + 1, std::string(name) + axes[k]);
      if (!x) return;
      v[k] = *x;
    }
    if (no_more(t, 4, std::string("the three numbers of ") + name)) out = v;
  }

  void read_end_mass(const std::vector<Token>& t) {
    if (!once(t[0])) return;
    const auto x = column(t, 1, "end_mass");
    if (!x) return;
    if (*x < 0) {
      error(t[1].col, "the end mass is " + std::string(t[1].text) + "; it cannot be negative");
      return;
    }
    if (no_more(t, 2, "end_mass's value")) out_.chain.end_mass = *x;
  }

  void read_joint(const std::vector<Token>& t) {
    std::array<double, table::kLinkColumns.size()> x{};
    for (std::size_t k = 0; k < x.size(); ++k) {
      const auto v = column(t, k + 1, table::kLinkColumns[k]);
      if (!v) return;
      x[k] = *v;
    }
    Link link;
    link.joint = t[0].text == "R" ? Link::Joint::Revolute : Link::Joint::Prismatic;
    link.a = x[0];
    link.alpha = x[1];
    link.d = x[2];
    link.theta = x[3];
    link.mass = x[4];
    link.com = Eigen::Vector3d(x[5], x[6], x[7]);
    link.inertia = Eigen::Vector3d(x[8], x[9], x[10]).asDiagonal();

    // Columns of the fields a check can blame; settings default to the name.
    std::array<int, 8> field_col{};
    field_col[static_cast<int>(LinkField::Geometry)] = t[1].col;
    field_col[static_cast<int>(LinkField::Mass)] = t[5].col;
    field_col[static_cast<int>(LinkField::Com)] = t[6].col;
    field_col[static_cast<int>(LinkField::Inertia)] = t[9].col;

    std::size_t k = table::kAfterLink;
    if (table::products_follow(t)) {
      std::array<double, 3> p{};
      for (int j = 0; j < 3; ++j) {
        const auto v = column(t, k + static_cast<std::size_t>(j), table::kProductColumns[j],
                              " (the off-diagonal inertias come as three: Ixy Ixz Iyz)");
        if (!v) return;
        p[static_cast<std::size_t>(j)] = *v;
      }
      link.inertia(0, 1) = link.inertia(1, 0) = p[0];
      link.inertia(0, 2) = link.inertia(2, 0) = p[1];
      link.inertia(1, 2) = link.inertia(2, 1) = p[2];
      k += 3;
    }

    static constexpr std::array<LinkField, 4> kSettingField = {
        LinkField::Friction, LinkField::Spring, LinkField::Rest, LinkField::Damper};
    std::array<bool, 4> given{};
    for (; k < t.size(); ++k) {
      const auto setting = joint_setting(t[k]);
      if (!setting) return;
      const std::size_t s = *setting;
      const std::string_view tok = t[k].text;
      const std::size_t eq = tok.find('=');
      if (given[s]) {
        error(t[k].col, std::string(table::kJointSettings[s]) + " is given twice on this line");
        return;
      }
      given[s] = true;
      const auto v = value(tok.substr(eq + 1), t[k].col + static_cast<int>(eq) + 1,
                         table::kJointSettings[s]);
      if (!v) return;
      double* target[4] = {&link.friction, &link.spring, &link.rest, &link.damper};
      *target[s] = *v;
      field_col[static_cast<int>(kSettingField[s])] = t[k].col;
    }

    if (const auto p = check_link(link)) {
      error(field_col[static_cast<int>(p->field)],
            "link " + std::to_string(out_.chain.links.size() + 1) + ": " + p->message);
      return;
    }
    out_.chain.links.push_back(link);
  }

  DhTable out_;
};

// --- the writer --------------------------------------------------------------------

std::string shortest(double x) {
  if (x == 0) return "0";  // also -0
  return interp::format_number(x);
}

// "k*pi/m" when it evaluates to exactly x, else the shortest decimal.
std::string angle(double x) {
  if (x == 0) return "0";
  for (int m = 1; m <= 12; ++m)
    for (int k = -4 * m; k <= 4 * m; ++k) {
      if (k == 0) continue;
      if ((k * std::numbers::pi) / m != x) continue;
      std::string s = k == 1 ? "pi" : k == -1 ? "-pi" : std::to_string(k) + "*pi";
      if (m != 1) s += "/" + std::to_string(m);
      return s;
    }
  return shortest(x);
}

}  // namespace

DhTable parse_dh_table(std::string_view text, std::string_view file_name) {
  return Reader(file_name).run(text);
}

DhTable read_dh_table(const std::string& path) {
  return table::read_table<DhTable>(path, parse_dh_table);
}

std::string write_dh_table(const Chain& chain) {
  std::ostringstream out;
  out << "\" Clyde arm table: Denavit-Hartenberg parameters and mass properties,\n"
         "\" one joint a line from the base (format: blocks/arm/dh_table.hpp).\n";
  const Eigen::Vector3d& g = chain.gravity;
  out << "gravity " << shortest(g.x()) << ' ' << shortest(g.y()) << ' ' << shortest(g.z()) << '\n';
  const Eigen::Vector3d& e = chain.end_point;
  out << "end_point " << shortest(e.x()) << ' ' << shortest(e.y()) << ' ' << shortest(e.z())
      << '\n';
  out << "end_mass " << shortest(chain.end_mass) << '\n';
  out << "\" joint a alpha d theta mass cx cy cz Ixx Iyy Izz [Ixy Ixz Iyz] [settings]\n";
  for (const Link& l : chain.links) {
    const bool rev = l.joint == Link::Joint::Revolute;
    out << (rev ? 'R' : 'P') << ' ' << shortest(l.a) << ' ' << angle(l.alpha) << ' '
        << shortest(l.d) << ' ' << angle(l.theta) << ' ' << shortest(l.mass);
    for (int k = 0; k < 3; ++k) out << ' ' << shortest(l.com[k]);
    for (int k = 0; k < 3; ++k) out << ' ' << shortest(l.inertia(k, k));
    const Eigen::Matrix3d& i = l.inertia;
    if (i(0, 1) != 0 || i(0, 2) != 0 || i(1, 2) != 0)
      out << ' ' << shortest(i(0, 1)) << ' ' << shortest(i(0, 2)) << ' ' << shortest(i(1, 2));
    if (l.friction != 0) out << " friction=" << shortest(l.friction);
    if (l.spring != 0) out << " spring=" << shortest(l.spring);
    if (l.rest != 0) out << " rest=" << (rev ? angle(l.rest) : shortest(l.rest));
    if (l.damper != 0) out << " damper=" << shortest(l.damper);
    out << '\n';
  }
  return out.str();
}

}  // namespace clyde::blocks::arm
