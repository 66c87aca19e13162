// The grammar of the macro control-flow commands, applied to the text after
// the verb: FOR name = first TO last [STEP step], NEXT [name], IF condition
// GOTO label, GOTO label, LABEL name, LET name = expression; and WRITE's
// items, sorted from the line's arguments. TO, STEP and GOTO end an
// expression because an expression cannot continue with a name, so they are
// keywords only at the top level (`to top`, `n*2 step 0.5`).
#include <boost/fusion/include/adapt_struct.hpp>

#include "lang/command_forms.hpp"
#include "lang/x3_parsers.hpp"

namespace clyde::raw {

struct Step {
  Name keyword;
  Operand value;
};

struct For {
  Name var;
  Operand first;
  Name to;
  Operand last;
  boost::optional<Step> step;
};

struct IfGoto {
  Operand condition;
  Name keyword;
  Name label;
};

struct Let {
  Name var;
  Operand value;
};

}  // namespace clyde::raw

BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Step, keyword, value)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::For, var, first, to, last, step)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::IfGoto, condition, keyword, label)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::Let, var, value)

namespace clyde::detail {

namespace {

// A keyword (lower case, whole word, any case in the text) with its place.
struct keyword_at_parser : x3::parser<keyword_at_parser> {
  using attribute_type = raw::Name;
  const char* word;
  constexpr explicit keyword_at_parser(const char* w) : word(w) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    const std::string_view w(word);
    if (!match_keyword(i, last, w)) return false;
    raw::Name n;
    n.begin = i;
    n.end = i + w.size();
    x3::traits::move_to(n, attr);
    first = n.end;
    return true;
  }
};
constexpr keyword_at_parser keyword_at(const char* w) { return keyword_at_parser(w); }

// Rule names are what the messages say. A name that is a whole sentence is
// the message itself; one starting with "after" follows "unexpected 'x'".
constexpr char kForUsage[] = "expected FOR name = first TO last [STEP step]";
constexpr char kNextUsage[] = "expected NEXT [name]";
constexpr char kLetUsage[] = "expected LET name = expression";
constexpr char kIfGoto[] = "expected 'GOTO label' after the condition of IF";
constexpr char kIfLabel[] = "expected a label after GOTO";
constexpr char kGotoUsage[] = "GOTO takes one label";
constexpr char kLabelUsage[] = "LABEL takes one name";
constexpr char kAfterExpression[] = "after the expression";
constexpr char kAfterLabel[] = "after the label";

struct for_form_id;
struct for_var_id : annotate_position {};
struct for_equals_id;
struct to_id;
struct step_part_id;
struct for_end_id;
struct next_form_id;
struct next_var_id : annotate_position {};
struct next_end_id;
struct if_form_id;
struct condition_id;
struct goto_keyword_id;
struct if_label_id : annotate_position {};
struct if_end_id;
struct goto_form_id;
struct goto_label_id : annotate_position {};
struct goto_end_id;
struct label_form_id;
struct label_name_id : annotate_position {};
struct label_end_id;
struct let_form_id;
struct let_var_id : annotate_position {};
struct let_equals_id;
struct let_end_id;
struct value_id;

x3::rule<for_form_id, raw::For> const for_form = "a FOR";
x3::rule<for_var_id, raw::Name> const for_var = kForUsage;
x3::rule<for_equals_id> const for_equals = kForUsage;
x3::rule<to_id, raw::Name> const to_keyword = kForUsage;
x3::rule<step_part_id, raw::Step> const step_part = "a STEP";
x3::rule<for_end_id> const for_end = kForUsage;
x3::rule<next_form_id, boost::optional<raw::Name>> const next_form = "a NEXT";
x3::rule<next_var_id, raw::Name> const next_var = kNextUsage;
x3::rule<next_end_id> const next_end = kNextUsage;
x3::rule<if_form_id, raw::IfGoto> const if_form = "an IF";
x3::rule<condition_id, raw::Operand> const condition = "a condition";
x3::rule<goto_keyword_id, raw::Name> const goto_keyword = kIfGoto;
x3::rule<if_label_id, raw::Name> const if_label = kIfLabel;
x3::rule<if_end_id> const if_end = kAfterLabel;
x3::rule<goto_form_id, raw::Name> const goto_form = "a GOTO";
x3::rule<goto_label_id, raw::Name> const goto_label = kGotoUsage;
x3::rule<goto_end_id> const goto_end = kGotoUsage;
x3::rule<label_form_id, raw::Name> const label_form = "a LABEL";
x3::rule<label_name_id, raw::Name> const label_name = kLabelUsage;
x3::rule<label_end_id> const label_end = kLabelUsage;
x3::rule<let_form_id, raw::Let> const let_form = "a LET";
x3::rule<let_var_id, raw::Name> const let_var = kLetUsage;
x3::rule<let_equals_id> const let_equals = kLetUsage;
x3::rule<let_end_id> const let_end = kAfterExpression;
x3::rule<value_id, raw::Operand> const value = "an expression";

// Names of variables take any identifier here, so that a keyword is
// reported as one (FormConverter::variable); labels may be any identifier.
auto const for_form_def =
    x3::expect[for_var] > for_equals > value > to_keyword > value > -step_part > for_end;
auto const for_var_def = name_parser(true);
auto const for_equals_def = x3::lit('=');
auto const to_keyword_def = keyword_at("to");
auto const step_part_def = keyword_at("step") > value;
auto const for_end_def = x3::eoi;
auto const next_form_def = -next_var > next_end;
auto const next_var_def = name_parser(true);
auto const next_end_def = x3::eoi;
auto const if_form_def = x3::expect[condition] > goto_keyword > if_label > if_end;
auto const condition_def = expression_parser{};
auto const goto_keyword_def = keyword_at("goto");
auto const if_label_def = name_parser(true);
auto const if_end_def = x3::eoi;
auto const goto_form_def = x3::expect[goto_label] > goto_end;
auto const goto_label_def = name_parser(true);
auto const goto_end_def = x3::eoi;
auto const label_form_def = x3::expect[label_name] > label_end;
auto const label_name_def = name_parser(true);
auto const label_end_def = x3::eoi;
auto const let_form_def = x3::expect[let_var] > let_equals > value > let_end;
auto const let_var_def = name_parser(true);
auto const let_equals_def = x3::lit('=');
auto const let_end_def = x3::eoi;
auto const value_def = expression_parser{};

BOOST_SPIRIT_DEFINE(for_form, for_var, for_equals, to_keyword, step_part, for_end, next_form,
                    next_var, next_end, if_form, condition, goto_keyword, if_label, if_end, goto_form,
                    goto_label, goto_end, label_form, label_name, label_end, let_form, let_var,
                    let_equals, let_end, value)

// An expectation failure of these rules as a sentence; the expression's own
// rules ("an expression", "a condition") are worded by describe_failure.
SyntaxError describe(std::string_view which, It where, const Source& source, It last) {
  It caret = skip_space(where, last, true);
  const Token tok = token_at(caret, last);
  if (tok.kind == Token::End) caret = where;
  const auto length = static_cast<uint32_t>(
      tok.kind == Token::End ? 1 : std::max<ptrdiff_t>(1, tok.end - tok.begin));
  if (tok.kind == Token::Bad) return {caret, unexpected(tok), 1};
  for (std::string_view sentence :
       {kForUsage, kNextUsage, kLetUsage, kIfGoto, kIfLabel, kGotoUsage, kLabelUsage})
    if (which == sentence) return {caret, std::string(sentence), length};
  for (std::string_view after : {kAfterExpression, kAfterLabel})
    if (which == after) return {caret, concat(unexpected(tok), " ", after), length};
  return describe_failure(which, where, {source, last, nullptr});
}

// Parses [first, last) whole with `rule`, whose parts are all expected, so
// that it fails only by an expectation failure.
template <typename Rule, typename Attr>
void parse_form(const Source& source, It first, It last, const Rule& rule, Attr& attr) {
  ParseState state;
  try {
    It i = first;
    if (!x3::phrase_parse(i, last, x3::with<source_tag>(source)[x3::with<state_tag>(state)[rule]],
                          skipper, attr))
      throw x3::expectation_failure<It>(first, x3::what(rule));
  } catch (const x3::expectation_failure<It>& e) {
    throw describe(e.which(), e.where(), source, last);
  }
}

// raw -> ast for the forms; names of variables must not be keywords, which
// could never be read back in an expression.
struct FormConverter {
  const Source& source;
  Converter convert{source};

  ast::Name variable(const raw::Name& n) const {
    const std::string_view text(n.begin, static_cast<size_t>(n.end - n.begin));
    if (is_keyword(text))
      throw SyntaxError{n.begin, concat("'", text, "' is a keyword and cannot name a variable"),
                        static_cast<uint32_t>(text.size())};
    return convert.name(n);
  }
  ast::ExprPtr expr(const raw::Operand& o) { return convert.expr(o); }
  uint32_t offset(It p) const { return convert.offset(p); }
};

// A word of WRITE is an expression when the whole of it parses as one.
ast::ExprPtr whole_expression(const Source& source, It first, It last) {
  try {
    raw::Operand o;
    It i = first;
    if (!parse_raw_expression(source, i, last, o) || skip_space(i, last, true) != last)
      return nullptr;
    return Converter(source).expr(o);
  } catch (const SyntaxError&) {
    return nullptr;
  }
}

ast::Write write_items(const Source& source, const ast::Command& cmd) {
  const It base = source.text().data();
  ast::Write w;
  for (const ast::CommandArg& a : cmd.args) {
    ast::WriteItem item;
    item.offset = a.offset;
    item.end = a.end;
    item.text = a.text;
    switch (a.kind) {
      case ast::CommandArg::Kind::Quoted:
        item.kind = ast::WriteItem::Kind::Text;
        break;
      case ast::CommandArg::Kind::Word:
        item.value = whole_expression(source, base + a.offset, base + a.end);
        item.kind = item.value ? ast::WriteItem::Kind::Expression : ast::WriteItem::Kind::Word;
        break;
      case ast::CommandArg::Kind::Assignment:
        throw SyntaxError{base + a.offset, "unexpected assignment here",
                          std::max<uint32_t>(1, a.end - a.offset)};
    }
    w.items.push_back(std::move(item));
  }
  return w;
}

}  // namespace

void parse_command_form(const Source& source, ast::Command& cmd) {
  const std::string& verb = cmd.verb.key;
  const It first = source.text().data() + cmd.rest_offset;
  const It last = source.text().data() + cmd.end;
  FormConverter c{source};
  if (verb == "for") {
    raw::For f;
    parse_form(source, first, last, for_form, f);
    ast::For out;
    out.var = c.variable(f.var);
    out.first = c.expr(f.first);
    out.to_offset = c.offset(f.to.begin);
    out.last = c.expr(f.last);
    if (f.step) {
      out.step_offset = c.offset(f.step->keyword.begin);
      out.step = c.expr(f.step->value);
    }
    cmd.form = std::move(out);
  } else if (verb == "next") {
    boost::optional<raw::Name> n;
    parse_form(source, first, last, next_form, n);
    ast::Next out;
    if (n) out.var = c.variable(*n);
    cmd.form = std::move(out);
  } else if (verb == "if") {
    raw::IfGoto f;
    parse_form(source, first, last, if_form, f);
    ast::IfGoto out;
    out.condition = c.expr(f.condition);
    out.goto_offset = c.offset(f.keyword.begin);
    out.label = c.convert.name(f.label);
    cmd.form = std::move(out);
  } else if (verb == "goto") {
    raw::Name n;
    parse_form(source, first, last, goto_form, n);
    cmd.form = ast::Goto{c.convert.name(n)};
  } else if (verb == "label") {
    raw::Name n;
    parse_form(source, first, last, label_form, n);
    cmd.form = ast::Label{c.convert.name(n)};
  } else if (verb == "let") {
    raw::Let f;
    parse_form(source, first, last, let_form, f);
    ast::Let out;
    out.var = c.variable(f.var);
    out.value = c.expr(f.value);
    cmd.form = std::move(out);
  } else if (verb == "write") {
    cmd.form = write_items(source, cmd);
  }  // any other command keeps no form
}

}  // namespace clyde::detail
