// Helpers for the parser tests: a Lisp-style printer of syntax trees, so
// that precedence and associativity read as "(- (^ x 2))", and the printed
// diagnostics of a parse.
#pragma once

#include <charconv>
#include <memory>
#include <sstream>
#include <string>

#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"
#include "lang/parse.hpp"

namespace clyde::testing {

inline SourcePtr source(std::string text, std::string name = "t.t") {
  return std::make_shared<const Source>(std::move(name), std::move(text));
}

inline const char* op_text(ast::BinaryOp op) {
  static const char* const names[] = {"+", "-", "*", "/",  "^",  "<",  "<=",
                                      ">", ">=", "==", "<>", "and", "or"};
  return names[static_cast<int>(op)];
}

// The shortest text that reads back as v.
inline std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Joins pieces (g++ 12 at -O3 warns, falsely, on `"text" + string`).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  ((s += std::string_view(parts)), ...);
  return s;
}

inline std::string tree(const ast::Expr& e) {
  struct Printer {
    std::string operator()(const ast::Number& n) const { return number_text(n.value); }
    std::string operator()(const ast::Ref& r) const {
      return r.system ? cat(r.name.text, "[", r.system->text, "]") : r.name.text;
    }
    std::string operator()(const ast::Unary& u) const {
      const char* op = u.op == ast::UnaryOp::Minus ? "-" : u.op == ast::UnaryOp::Plus ? "+" : "not";
      return cat("(", op, " ", tree(*u.operand), ")");
    }
    std::string operator()(const ast::Binary& b) const {
      return cat("(", op_text(b.op), " ", tree(*b.lhs), " ", tree(*b.rhs), ")");
    }
    std::string operator()(const ast::Call& c) const {
      std::string s = cat("(", c.function.text, "()");
      for (const auto& a : c.args) s += cat(" ", tree(*a));
      return s + ")";
    }
    std::string operator()(const ast::Conditional& c) const {
      return cat("(if ", tree(*c.condition), " ", tree(*c.then_value), " ", tree(*c.else_value),
                 ")");
    }
  };
  return std::visit(Printer{}, e.node);
}

inline std::string printed(const Diagnostics& d) {
  std::ostringstream s;
  print(s, d);
  return s.str();
}

// Command lines parsed as a command file named "cmd", with the printed errors.
struct Commands {
  ast::CommandFile file;
  std::string errors;
};

inline Commands commands(const std::string& text) {
  Diagnostics d;
  Commands c;
  c.file = parse_command_file(source(text, "cmd"), d);
  c.errors = printed(d);
  return c;
}

// The tree of `text` as one expression, or its printed errors.
inline std::string expr(const std::string& text) {
  auto src = source(text);
  Diagnostics d;
  ast::ExprPtr e = parse_expression(src, 0, static_cast<uint32_t>(text.size()), d);
  if (!e) return printed(d);
  return tree(*e);
}

inline const char* kind_text(ast::DeclKind k) {
  static const char* const names[] = {"input", "output", "state", "der", "new", "time", "tsamp"};
  return names[static_cast<int>(k)];
}

// Everything a system file parsed to, one item a line.
inline std::string dump(const ast::SystemFile& f) {
  std::string s;
  for (const ast::System& sys : f.systems) {
    static const char* const kinds[] = {"continuous", "discrete", "connecting"};
    s += cat(kinds[static_cast<int>(sys.kind)], " ", sys.name.text, "\n");
    for (const auto& d : sys.declarations) {
      s += cat("  ", kind_text(d.kind));
      for (const auto& n : d.names) s += cat(" ", n.text);
      s += "\n";
    }
    for (const auto& m : sys.sections)
      s += m.starts == ast::Section::Initial ? "  INITIAL\n" : "  SORT\n";
    for (const auto& a : sys.assignments)
      s += cat("  ", a.target.name.text,
               a.target.system ? cat("[", a.target.system->text, "]") : std::string(),
               a.section == ast::Section::Initial ? " =i " : " = ", tree(a.value), "\n");
    for (const auto& v : sys.values) s += cat("  ", v.name.text, ": ", tree(v.value), "\n");
    for (const auto& w : sys.whens) {
      s += cat("  when ", tree(w.condition), w.section == ast::Section::Initial ? " theni" : " then");
      for (size_t i = 0; i < w.resets.size(); ++i)
        s += cat(i ? ", " : " ", w.resets[i].target.name.text,
                 w.resets[i].target.system ? cat("[", w.resets[i].target.system->text, "]")
                                           : std::string(),
                 " = ", tree(w.resets[i].value));
      s += "\n";
    }
  }
  return s;
}

struct Parsed {
  ast::SystemFile file;
  std::string errors;
  size_t error_count = 0;
};

inline Parsed system_file(const std::string& text, std::string name = "t.t") {
  Diagnostics d;
  Parsed p;
  p.file = parse_system_file(source(text, std::move(name)), d);
  p.errors = printed(d);
  p.error_count = d.size();
  return p;
}

// The printed errors of a system file.
inline std::string system_errors(const std::string& text) { return system_file(text).errors; }

}  // namespace clyde::testing
