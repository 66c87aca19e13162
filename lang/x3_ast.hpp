// The parser's own syntax tree, shaped for Spirit X3's attribute rules: an
// operand and a flat chain of (operator, operand) per precedence level, as in
// X3's calc examples. A level that holds a single operand passes it on
// unwrapped, so `x` costs no chains. Nodes hold pointers into the source
// text; x3_ast.cpp turns the tree into the ast:: tree (associativity,
// offsets, depth limit).
#pragma once

#include <utility>
#include <vector>

#include <boost/fusion/include/adapt_struct.hpp>
#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>

#include "lang/ast.hpp"
#include "lang/grammar_common.hpp"

namespace clyde::raw {

namespace x3 = boost::spirit::x3;
using detail::It;

// Set by the rules' on_success: first and one past the last byte.
struct Pos {
  It begin = nullptr;
  It end = nullptr;
};

struct Name : Pos {};
struct Number : Pos {};

struct Call;
struct Conditional;
struct Chain;
struct Prefix;

struct Ref : Pos {
  Name name;
  boost::optional<Name> system;
};

struct Operand : x3::variant<Number, Ref, x3::forward_ast<Call>, x3::forward_ast<Conditional>,
                             x3::forward_ast<Chain>, x3::forward_ast<Prefix>> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Operation {
  ast::BinaryOp op;
  Operand operand;
};

// first op1 operand1 op2 operand2 ...; one precedence level. A chain of
// powers holds Prefix operands: `2^-x^2` is 2 ^ (-(x ^ 2)). A parenthesized
// expression is a chain without operators spanning the parentheses.
struct Chain : Pos {
  Operand first;
  std::vector<Operation> rest;
};

// Unary operators (each with its place) applied to an operand, outermost
// first.
struct Prefix : Pos {
  std::vector<std::pair<ast::UnaryOp, It>> ops;
  Operand operand;
};

struct Call : Pos {
  Name function;
  std::vector<Operand> args;
};

struct Conditional : Pos {
  Operand condition, then_value, else_value;
};

// ---- system files ----

struct Header : Pos {
  ast::SystemKind kind = ast::SystemKind::Continuous;
  Name name;
};

struct Declaration : Pos {
  ast::DeclKind kind = ast::DeclKind::Input;
  std::vector<Name> names;
};

struct SectionMark : Pos {
  ast::Section starts = ast::Section::Initial;
};

// `target = value` (op '=') or `name: value` (op ':').
struct Definition : Pos {
  Ref target;
  char op = '=';
  Operand value;
};

// `state = value` after WHEN ... THEN.
struct Reset : Pos {
  Ref target;
  Operand value;
};

// WHEN condition THEN reset, reset ...
struct When : Pos {
  Operand condition;
  std::vector<Reset> resets;
};

using Statement = x3::variant<Declaration, SectionMark, Definition, When>;

// ---- command lines ----

// The assignment rule fills only target and value (the adapted members), so
// the kind it leaves is the default; word and quoted arguments set theirs.
struct CommandArg : Pos {
  ast::CommandArg::Kind kind = ast::CommandArg::Kind::Assignment;
  std::string text;
  Ref target;
  Operand value;
};

struct Command : Pos {
  Name verb;
  std::vector<CommandArg> args;
};

}  // namespace clyde::raw

BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Ref, name, system)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Operation, op, operand)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Call, function, args)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Conditional, condition, then_value, else_value)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Header, kind, name)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Declaration, kind, names)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Definition, target, op, value)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Reset, target, value)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::When, condition, resets)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::CommandArg, target, value)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Command, verb, args)

namespace clyde::detail {

// Parses the longest expression that starts at `first` (after blanks, comments
// and line ends) and ends before `last`. Returns false, leaving `first`, when
// no expression starts there; throws SyntaxError for a malformed one.
bool parse_raw_expression(const Source& source, It& first, It last, raw::Operand& out);

// raw -> ast: associativity, offsets, literal values. Throws SyntaxError
// ("number out of range", "expression too long").
class Converter {
 public:
  explicit Converter(const Source& source) : base_(source.text().data()) {}

  ast::ExprPtr expr(const raw::Operand& o);
  ast::Name name(const raw::Name& n) const;
  ast::Ref ref(const raw::Ref& r) const;
  uint32_t offset(It p) const { return static_cast<uint32_t>(p - base_); }

 private:
  struct Built {
    ast::ExprPtr expr;
    int depth = 0;  // operator nodes on the longest path
  };
  struct Visit;
  Built chain(const raw::Chain& c);
  Built operand(const raw::Operand& o);
  Built power(const raw::Chain& c);
  Built apply_prefix(const raw::Prefix& p, Built operand);
  Built number(const raw::Number& n) const;
  Built binary(ast::BinaryOp op, Built lhs, Built rhs, It chain_begin) const;

  It base_;
};

}  // namespace clyde::detail
