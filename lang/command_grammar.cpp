// Command lines: a verb, then blank-separated arguments, each an assignment
// `name: expr` / `name[sys]: expr`, a 'quoted string' or a bare word; then
// the form of the control-flow commands (command_forms_grammar.cpp).
#include "lang/command_forms.hpp"
#include "lang/parse.hpp"
#include "lang/x3_parsers.hpp"

namespace clyde {

namespace detail {
namespace {

using Kind = ast::CommandArg::Kind;

bool ends_word(char c) {
  return is_blank(c) || is_line_end(c) || c == '\'' || c == '"' ||
         (is_bad_char(c) && static_cast<unsigned char>(c) < 0x80);
}

// Any run of characters but blanks, quotes and control bytes (non-ASCII
// bytes are allowed: file names). Within parentheses that close on the
// line blanks belong to the word, so that `simu 0 (1 + 1)` and
// `syst b=springbeam(2, a)` are one argument each, as they are typed.
struct word_parser : x3::parser<word_parser> {
  using attribute_type = raw::CommandArg;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& attr) const {
    It j = first;
    int depth = 0;
    while (j != last && (!ends_word(*j) || (depth > 0 && is_blank(*j)))) {
      depth += *j == '(' ? 1 : (*j == ')' && depth > 0 ? -1 : 0);
      ++j;
    }
    if (depth > 0) {  // a parenthesis left open: blanks separate after all
      j = first;
      while (j != last && !ends_word(*j)) ++j;
    }
    if (j == first) return false;
    raw::CommandArg a;
    a.kind = Kind::Word;
    a.text.assign(first, j);
    a.begin = first;
    a.end = j;
    x3::traits::move_to(std::move(a), attr);
    first = j;
    return true;
  }
};

// 'text', with '' standing for one quote.
struct quoted_parser : x3::parser<quoted_parser> {
  using attribute_type = raw::CommandArg;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& attr) const {
    if (first == last || *first != '\'') return false;
    raw::CommandArg a;
    a.kind = Kind::Quoted;
    It j = first + 1;
    for (;;) {
      if (j == last || is_line_end(*j))
        throw SyntaxError{first, "unterminated string (missing ')", 1};
      if (*j == '\'') {
        if (j + 1 != last && j[1] == '\'') {
          a.text += '\'';
          j += 2;
          continue;
        }
        ++j;
        break;
      }
      if (is_bad_char(*j) && static_cast<unsigned char>(*j) < 0x80)
        throw SyntaxError{j, unexpected(token_at(j, last)), 1};
      a.text += *j++;
    }
    a.begin = first;
    a.end = j;
    x3::traits::move_to(std::move(a), attr);
    first = j;
    return true;
  }
};

struct command_line_id : annotate_position {};
struct verb_id : annotate_position {};
struct argument_id : annotate_position {};
struct assignment_id : annotate_position {};
struct target_id : annotate_position {};
struct target_name_id : annotate_position {};
struct value_id;  // the expression records its own place
struct blanks_id;
struct gap_id;
struct end_of_command_id;

x3::rule<command_line_id, raw::Command> const command_line = "a command";
x3::rule<verb_id, raw::Name> const verb = "a command name";
x3::rule<argument_id, raw::CommandArg> const argument = "an argument";
x3::rule<assignment_id, raw::CommandArg> const assignment = "an assignment";
x3::rule<target_id, raw::Ref> const target = "a name";
x3::rule<target_name_id, raw::Name> const target_name = "a name";
x3::rule<value_id, raw::Operand> const value = "a value";
x3::rule<blanks_id> const blanks = "blanks";
x3::rule<gap_id> const gap = "a blank";
x3::rule<end_of_command_id> const end_of_command = "end of command";

auto const blank = x3::lit(' ') | x3::lit('\t');

// No skipper: blanks separate arguments, so the grammar places them itself.
auto const command_line_def = verb >> *(gap >> argument) >> blanks > end_of_command;
auto const verb_def = name_parser(true);
auto const argument_def = assignment | quoted_parser{} | word_parser{};
// `m3: 0.1`, `m3:0.1`, `m3 : 0.1`; once the colon is seen a value must follow,
// and it runs as far as an expression can.
auto const assignment_def = target >> blanks >> ':' > value;
auto const target_def = target_name >> -('[' >> target_name >> ']');
auto const target_name_def = name_parser(true);
auto const value_def = expression_parser{};
auto const blanks_def = *blank;
auto const gap_def = +blank;
auto const end_of_command_def = -('"' >> *x3::omit[x3::char_]) >> x3::eoi;

BOOST_SPIRIT_DEFINE(command_line, verb, argument, assignment, target, target_name, value, blanks,
                    gap, end_of_command)

}  // namespace
}  // namespace detail

namespace {

using namespace detail;

// Parses one command line [begin, end) (no line end inside). Returns false
// after reporting.
bool parse_command(const SourcePtr& source, It begin, It end, ast::Command& out,
                   Diagnostics& diags) {
  ParseState state;
  Converter convert(*source);
  try {
    raw::Command cmd;
    It i = begin;
    if (!x3::parse(i, end, x3::with<source_tag>(*source)[x3::with<state_tag>(state)[command_line]],
                   cmd)) {
      const Token t = token_at(begin, end);
      throw SyntaxError{begin,
                        t.kind == Token::Bad
                            ? unexpected(t)
                            : concat("expected a command name, found '", show(t), "'"),
                        static_cast<uint32_t>(std::max<ptrdiff_t>(1, t.end - t.begin))};
    }
    out.verb = convert.name(cmd.verb);
    out.offset = convert.offset(cmd.verb.begin);
    out.rest_offset = convert.offset(cmd.verb.end);
    out.end = cmd.args.empty() ? out.rest_offset : convert.offset(cmd.args.back().end);
    for (raw::CommandArg& a : cmd.args) {
      ast::CommandArg arg;
      arg.kind = a.kind;
      arg.offset = convert.offset(a.begin);
      arg.end = convert.offset(a.end);
      if (a.kind == Kind::Assignment) {
        const Token name{Token::Ident, a.target.name.begin, a.target.name.end};
        if (std::string k = keyword_as_name(name); !k.empty())
          throw SyntaxError{name.begin, k, static_cast<uint32_t>(name.end - name.begin)};
        arg.text.assign(a.begin, a.end);
        arg.target = convert.ref(a.target);
        arg.value = convert.expr(a.value);
      } else {
        arg.text = std::move(a.text);
      }
      out.args.push_back(std::move(arg));
    }
    parse_command_form(*source, out);
    return true;
  } catch (const x3::expectation_failure<It>& e) {
    report(diags, source, describe_failure(e.which(), e.where(), {*source, end, &state.open}));
  } catch (const SyntaxError& e) {
    report(diags, source, e);
  }
  return false;
}

}  // namespace

namespace {

ast::CommandFile parse_commands(const SourcePtr& source, Diagnostics& diags) {
  ast::CommandFile file;
  file.source = source;
  const std::string& text = source->text();
  It p = text.data();
  const It end = p + text.size();
  while (p != end) {
    It eol = p;
    while (eol != end && !is_line_end(*eol)) ++eol;
    It first = p;
    while (first != eol && is_blank(*first)) ++first;
    if (first != eol && *first != '"') {
      ast::Command cmd;
      if (parse_command(source, first, eol, cmd, diags)) file.commands.push_back(std::move(cmd));
    }
    p = eol;
    if (p != end && *p == '\r' && p + 1 != end && p[1] == '\n') ++p;
    if (p != end) ++p;
  }
  return file;
}

}  // namespace

ast::CommandFile parse_command_file(const SourcePtr& source, Diagnostics& diags) {
  const std::string& text = source->text();
  if (!detail::may_nest_deeply(text.data(), text.data() + text.size()))
    return parse_commands(source, diags);
  ast::CommandFile file;
  detail::run_on_large_stack([&] { file = parse_commands(source, diags); });
  return file;
}

}  // namespace clyde
