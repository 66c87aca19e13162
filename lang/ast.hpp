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

// WHEN condition THEN state = value, state = value ...: when the condition
// becomes true (the solver locates the instant), the states take the new
// values, all computed from the values just before.
struct Reset {
  Ref target;
  Expr value;
  uint32_t offset = 0;  // of the target
};

struct When {
  Expr condition;
  std::vector<Reset> resets;
  Section section = Section::Dynamic;
  uint32_t offset = 0;  // of the WHEN keyword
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
  std::vector<When> whens;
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

// ---- macro control flow ----
// The commands with a syntax of their own, parsed with the line. Expressions
// are whole language expressions; their names (macro arguments, LET
// variables, model variables) are resolved when the command runs.

// FOR var = first TO last [STEP step]. TO and STEP end an expression only
// at its top level, so `for i = 1 to n*2 step 0.5` and `to top` both work.
struct For {
  Name var;
  ExprPtr first, last;
  ExprPtr step;                // null without STEP (a step of 1)
  uint32_t to_offset = 0;      // of the TO keyword
  uint32_t step_offset = 0;    // of the STEP keyword, when there is one
};

// NEXT [var]
struct Next {
  std::optional<Name> var;
};

// IF condition GOTO label
struct IfGoto {
  ExprPtr condition;
  Name label;
  uint32_t goto_offset = 0;  // of the GOTO keyword
};

// GOTO label
struct Goto {
  Name label;
};

// LABEL name (any identifier, keywords included)
struct Label {
  Name name;
};

// LET var = value
struct Let {
  Name var;
  ExprPtr value;
};

// One item of WRITE: 'quoted text' (shown as it is), a word that parses
// whole as an expression (shown as its value; `text` is kept for when it has
// none, e.g. a macro argument holding a file name), or any other word
// (`out/x.csv`, `run$i`), shown as it is after `$` expansion.
struct WriteItem {
  enum class Kind { Text, Expression, Word };
  Kind kind = Kind::Word;
  std::string text;  // the unquoted text, or the word as written
  ExprPtr value;     // Expression only
  uint32_t offset = 0;
  uint32_t end = 0;
};

// WRITE item ... (an assignment argument is an error)
struct Write {
  std::vector<WriteItem> items;
};

// What a command line is besides its verb and arguments: monostate for
// every command without a syntax of its own.
using CommandForm = std::variant<std::monostate, For, Next, IfGoto, Goto, Label, Let, Write>;

struct Command {
  Name verb;                  // first word of the line
  std::vector<CommandArg> args;
  uint32_t offset = 0;        // of the verb
  uint32_t rest_offset = 0;   // first byte after the verb (for re-parsing)
  uint32_t end = 0;           // end of the line's text (before any comment)
  CommandForm form;           // FOR, NEXT, IF, GOTO, LABEL, LET and WRITE
};

// A command file: one command per non-blank, non-comment line, in order.
struct CommandFile {
  SourcePtr source;
  std::vector<Command> commands;
};

}  // namespace clyde::ast
