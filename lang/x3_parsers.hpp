// Hand-written X3 primitives shared by the grammars: the skipper, names and
// keywords (case-insensitive, whole words), numbers, the directives that
// bound nesting -- `nested` (an opener such as '(' or IF, then its inside),
// `parens` and `prefix` (a run of unary operators, then their operand) --
// and `chain`, one precedence level.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "lang/grammar_common.hpp"
#include "lang/x3_ast.hpp"

namespace clyde::detail {

namespace x3 = boost::spirit::x3;

// Context entries: the ParseState of one parse, and the Source.
struct state_tag;
struct source_tag;

struct ParseState {
  int depth = 0;
  // Pushed when an opener is parsed, popped when its inside returns; left as
  // it is when an exception escapes, so the handler sees what was open.
  std::vector<Opener> open;
};

// Blanks, line ends and `"` comments. Within a logical line only the line ends
// of a continued statement remain, so skipping them is safe.
struct skipper_parser : x3::parser<skipper_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr&) const {
    It p = skip_space(first, last, true);
    if (p == first) return false;
    first = p;
    return true;
  }
};
inline constexpr skipper_parser skipper{};

// An identifier; a reserved word is not a name unless `keywords_allowed`
// (command verbs may be `end`).
struct name_parser : x3::parser<name_parser> {
  using attribute_type = raw::Name;
  bool keywords_allowed = false;
  constexpr explicit name_parser(bool keywords) : keywords_allowed(keywords) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    if (i == last || !is_ident_start(*i)) return false;
    It j = i;
    while (j != last && is_ident_char(*j)) ++j;
    if (!keywords_allowed && is_keyword(std::string_view(i, static_cast<size_t>(j - i))))
      return false;
    raw::Name n;
    n.begin = i;
    n.end = j;
    x3::traits::move_to(n, attr);
    first = j;
    return true;
  }
};

struct keyword_parser : x3::parser<keyword_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  const char* word;  // lower case
  constexpr explicit keyword_parser(const char* w) : word(w) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr&) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    const std::string_view w(word);
    if (!match_keyword(i, last, w)) return false;
    first = i + w.size();
    return true;
  }
};
inline constexpr keyword_parser kw(const char* w) { return keyword_parser(w); }

// 1  1.5  .5  1.  1e-3  2.5E+3. A letter, digit or point right after a
// number ("2x", "1.5.3") is an error, not the start of the next token.
struct number_parser : x3::parser<number_parser> {
  using attribute_type = raw::Number;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    It j = i;
    bool digits = false;
    while (j != last && is_digit(*j)) ++j, digits = true;
    if (j != last && *j == '.') {
      It k = j + 1;
      while (k != last && is_digit(*k)) ++k, digits = true;
      if (!digits) return false;
      j = k;
    }
    if (!digits) return false;
    if (j != last && (*j == 'e' || *j == 'E')) {
      It k = j + 1;
      if (k != last && (*k == '+' || *k == '-')) ++k;
      if (k != last && is_digit(*k)) {
        while (k != last && is_digit(*k)) ++k;
        j = k;
      }
    }
    if (j != last && (is_ident_char(*j) || *j == '.')) {
      const Token t = token_at(i, last);
      throw SyntaxError{i, concat("malformed number '", show(t), "'"),
                        static_cast<uint32_t>(t.end - t.begin)};
    }
    raw::Number n;
    n.begin = i;
    n.end = j;
    x3::traits::move_to(n, attr);
    first = j;
    return true;
  }
};

// opener, then body with the opener remembered: nested('(', lit('('), inside).
template <typename Open, typename Body>
struct nested_parser : x3::parser<nested_parser<Open, Body>> {
  using attribute_type = typename Body::attribute_type;
  char kind;
  Open open;
  Body body;
  constexpr nested_parser(char k, Open o, Body b) : kind(k), open(o), body(b) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    const It at = i;
    x3::unused_type none;
    if (!open.parse(i, last, ctx, rctx, none)) return false;
    ParseState& st = x3::get<state_tag>(ctx);
    if (++st.depth > kMaxNesting) throw too_deep(at);
    st.open.push_back({kind, at});
    const bool ok = body.parse(i, last, ctx, rctx, attr);
    st.open.pop_back();
    --st.depth;
    if (ok) first = i;
    return ok;
  }
};
template <typename Open, typename Body>
constexpr auto nested(char kind, Open open, Body body) {
  return nested_parser<typename x3::extension::as_parser<Open>::value_type, Body>(
      kind, x3::as_parser(open), body);
}

// '(' body ')' as a chain without operators that spans the parentheses (the
// body parses its own ')').
template <typename Body>
struct parens_parser : x3::parser<parens_parser<Body>> {
  using attribute_type = raw::Chain;
  Body body;
  constexpr explicit parens_parser(Body b) : body(b) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    if (i == last || *i != '(') return false;
    const It at = i++;
    ParseState& st = x3::get<state_tag>(ctx);
    if (++st.depth > kMaxNesting) throw too_deep(at);
    st.open.push_back({'(', at});
    raw::Chain c;
    const bool ok = body.parse(i, last, ctx, rctx, c.first);
    st.open.pop_back();
    --st.depth;
    if (!ok) return false;
    c.begin = at;
    c.end = i;
    x3::traits::move_to(std::move(c), attr);
    first = i;
    return true;
  }
};
template <typename Body>
constexpr auto parens(Body body) {
  return parens_parser<Body>(body);
}

// Unary operators (signs, or NOT when `logical`), each one nesting level,
// then `body`. Operators without an operand are an expectation failure;
// without operators the operand is passed on as it is.
template <typename Body>
struct prefix_parser : x3::parser<prefix_parser<Body>> {
  using attribute_type = raw::Operand;
  bool logical;
  Body body;
  constexpr prefix_parser(bool l, Body b) : logical(l), body(b) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    ParseState& st = x3::get<state_tag>(ctx);
    raw::Prefix out;
    It i = first;
    for (;;) {
      It j = i;
      x3::skip_over(j, last, ctx);
      ast::UnaryOp op;
      It next;
      if (logical) {
        if (!match_keyword(j, last, "not")) break;
        op = ast::UnaryOp::Not;
        next = j + 3;
      } else if (j != last && (*j == '-' || *j == '+')) {
        op = *j == '-' ? ast::UnaryOp::Minus : ast::UnaryOp::Plus;
        next = j + 1;
      } else {
        break;
      }
      if (++st.depth > kMaxNesting) throw too_deep(j);
      out.ops.emplace_back(op, j);
      i = next;
    }
    raw::Operand operand;
    const bool ok = body.parse(i, last, ctx, rctx, operand);
    st.depth -= static_cast<int>(out.ops.size());
    if (!ok) {
      if (!out.ops.empty()) throw x3::expectation_failure<It>(i, "an expression");
      return false;
    }
    if (out.ops.empty()) {
      x3::traits::move_to(std::move(operand), attr);
    } else {
      out.begin = out.ops.front().second;
      out.end = i;
      out.operand = std::move(operand);
      x3::traits::move_to(raw::Operand(std::move(out)), attr);
    }
    first = i;
    return true;
  }
};
template <typename Body>
constexpr auto prefix(bool logical, Body body) {
  return prefix_parser<Body>(logical, body);
}

// head (op operand)*, one precedence level: head >> *(op > operand), built
// by hand so that a lone head is passed on without a chain around it. With
// `single`, a second operator is the expectation failure "no chained
// relation" (a < b < c).
template <typename Head, typename Op, typename Rest>
struct chain_parser : x3::parser<chain_parser<Head, Op, Rest>> {
  using attribute_type = raw::Operand;
  Head head;
  Op op;
  Rest rest;
  bool single;
  constexpr chain_parser(Head h, Op o, Rest r, bool s) : head(h), op(o), rest(r), single(s) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    const It begin = i;
    raw::Operand lhs;
    if (!head.parse(i, last, ctx, rctx, lhs)) return false;
    raw::Chain chain;
    for (;;) {
      It j = i;
      ast::BinaryOp o;
      if (!op.parse(j, last, ctx, rctx, o)) break;
      raw::Operand rhs;
      if (!rest.parse(j, last, ctx, rctx, rhs))
        throw x3::expectation_failure<It>(j, x3::what(rest));
      chain.rest.push_back({o, std::move(rhs)});
      i = j;
      if (single) {
        ast::BinaryOp again;
        if (op.parse(j, last, ctx, rctx, again))
          throw x3::expectation_failure<It>(i, "no chained relation");
        break;
      }
    }
    if (chain.rest.empty()) {
      x3::traits::move_to(std::move(lhs), attr);
    } else {
      chain.first = std::move(lhs);
      chain.begin = begin;
      chain.end = i;
      x3::traits::move_to(raw::Operand(std::move(chain)), attr);
    }
    first = i;
    return true;
  }
};
template <typename Head, typename Op, typename Rest>
constexpr auto chain(Head head, Op op, Rest rest, bool single = false) {
  return chain_parser<Head, Op, Rest>(head, op, rest, single);
}

// The expression grammar of expression_grammar.cpp, callable from the other
// grammars without instantiating it again.
struct expression_parser : x3::parser<expression_parser> {
  using attribute_type = raw::Operand;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    const Source& source = x3::get<source_tag>(ctx);
    raw::Operand c;
    if (!parse_raw_expression(source, first, last, c)) return false;
    x3::traits::move_to(std::move(c), attr);
    return true;
  }
};

// Rules whose attribute derives from raw::Pos record where they matched.
struct annotate_position {
  template <typename Attr, typename Ctx>
  void on_success(It const& first, It const& last, Attr& attr, Ctx const&) const {
    if constexpr (std::is_base_of_v<raw::Pos, Attr>) {
      attr.begin = first;
      attr.end = last;
    }
  }
};

}  // namespace clyde::detail
