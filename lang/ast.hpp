// The syntax tree of system files and command lines. Every node carries the
// byte offset where it starts in its Source, so that the checker, the sorter
// and the commands report through the same diagnostics as the parser.
// The tree knows nothing about numbers beyond literals, or about time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lang/source.hpp"

namespace clyde::ast {

// An identifier as written (`text`, shown to users) and its lower-case
// `key` (names are case-insensitive, SIMNON's rule).
struct Name {
  std::string text;
  std::string key;
  uint32_t offset = 0;
  uint32_t length() const { return static_cast<uint32_t>(text.size()); }
};

Name make_name(std::string text, uint32_t offset);
std::string lower(std::string_view s);
// Whether `s` is a name of the language: a letter or _, then letters,
// digits and _.
bool is_identifier(std::string_view s);

enum class UnaryOp { Minus, Plus, Not };
enum class BinaryOp { Add, Sub, Mul, Div, Pow, Lt, Le, Gt, Ge, Eq, Ne, And, Or };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Number {
  double value = 0;
};

// `x`, or `x[sys]` naming a variable of another system.
struct Ref {
  Name name;
  std::optional<Name> system;
};

struct Unary {
  UnaryOp op;
  ExprPtr operand;
};

struct Binary {
  BinaryOp op;
  ExprPtr lhs, rhs;
};

struct Call {
  Name function;
  std::vector<ExprPtr> args;
};

// IF condition THEN value ELSE value; nests through the else branch.
struct Conditional {
  ExprPtr condition, then_value, else_value;
};

struct Expr {
  uint32_t offset = 0;  // first byte of the expression
  uint32_t end = 0;     // one past its last byte
  std::variant<Number, Ref, Unary, Binary, Call, Conditional> node;
};

// ---- system files --------------------------------------------------------

enum class SystemKind { Continuous, Discrete, Connecting };
enum class DeclKind { Input, Output, State, Der, New, Time, Tsamp };

// INPUT u v, STATE x y, ... ; several lines of one kind add up.
struct Declaration {
  DeclKind kind;
  uint32_t offset = 0;  // of the keyword
  std::vector<Name> names;
};

// Statements after INITIAL (up to SORT) run once per simulation; all others
// run at every evaluation.
enum class Section { Dynamic, Initial };

// v = expr, or in a connecting system u[sys] = expr.
struct Assignment {
  Ref target;
  Expr value;
  Section section = Section::Dynamic;
  uint32_t offset = 0;
};

// name: value -- a parameter's default, a state's initial value or an
// input's default.
struct ValueDef {
  Name name;
  Expr value;
  uint32_t offset = 0;
};

// The INITIAL and SORT keywords, kept for diagnostics (a SORT without an
// INITIAL, two INITIALs).
struct SectionMark {
  Section starts;  // Initial for INITIAL, Dynamic for SORT
  uint32_t offset = 0;
};

struct System {
  SystemKind kind = SystemKind::Continuous;
  Name name;
  uint32_t offset = 0;      // of the kind keyword
  uint32_t end_offset = 0;  // of the END keyword
  std::vector<Declaration> declarations;
  std::vector<Assignment> assignments;
  std::vector<ValueDef> values;
  std::vector<SectionMark> sections;
};

struct SystemFile {
  SourcePtr source;
  std::vector<System> systems;
};

// ---- command lines -------------------------------------------------------

// One argument of a command: a bare word (any run of non-blank characters,
// e.g. `10`, `out/fig.csv`, `x2(x1)`), a 'quoted string' (quotes removed, ''
// inside stands for one quote), or an assignment `name: expr` /
// `name[sys]: expr` whose value runs as far as an expression can.
struct CommandArg {
  enum class Kind { Word, Quoted, Assignment };
  Kind kind = Kind::Word;
  std::string text;  // Word / Quoted: the word or the unquoted string
  uint32_t offset = 0;
  uint32_t end = 0;
  std::optional<Ref> target;  // Assignment only
  ExprPtr value;              // Assignment only
};

struct Command {
  Name verb;                  // first word of the line
  std::vector<CommandArg> args;
  uint32_t offset = 0;        // of the verb
  uint32_t rest_offset = 0;   // first byte after the verb (for re-parsing)
  uint32_t end = 0;           // end of the line's text (before any comment)
};

// A command file: one command per non-blank, non-comment line, in order.
struct CommandFile {
  SourcePtr source;
  std::vector<Command> commands;
};

}  // namespace clyde::ast
