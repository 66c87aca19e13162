// The grammar of argument forms parsed when a command runs (see
// argument_forms.hpp): `x[sys]`, `y(x)`, `[NAME=]TYPE(ARG,...)` /
// `[NAME=]FILE.csv` and `$` templates. No skipper: an argument is one word.
#include <boost/fusion/include/adapt_struct.hpp>

#include "lang/argument_forms.hpp"
#include "lang/x3_parsers.hpp"

namespace clyde::raw {

struct PlotItem {
  Ref y;
  boost::optional<Ref> x;
};

struct BlockCall {
  Name type;
  boost::optional<std::vector<boost::optional<Name>>> args;
};

struct BlockBody : x3::variant<Name, BlockCall> {
  using base_type::base_type;
  using base_type::operator=;
};

struct BlockSpec {
  boost::optional<Name> alias;
  BlockBody body;
};

struct Literal : Pos {};
struct Dollar : Pos {};
// $name or ${name}: the piece spans the dollar (and braces), `name` the name.
struct NameRef : Pos {
  Name name;
};

using Piece = x3::variant<Literal, Dollar, NameRef>;

}  // namespace clyde::raw

BOOST_FUSION_ADAPT_STRUCT(clyde::raw::PlotItem, y, x)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::BlockCall, type, args)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::BlockSpec, alias, body)
BOOST_FUSION_ADAPT_STRUCT(clyde::raw::NameRef, name)

namespace clyde {

bool ast::WordTemplate::has_names() const {
  for (const TemplatePiece& p : pieces)
    if (p.kind == TemplatePiece::Kind::Name) return true;
  return false;
}

namespace detail {
namespace {

bool not_dollar(char c) { return c != '$'; }
bool not_brace(char c) { return c != '}'; }
bool in_block_arg(char c) { return c != ',' && c != '(' && c != ')'; }

// A run of bytes that `keep` accepts (at least one unless `may_be_empty`),
// non-ASCII bytes included: file names are UTF-8.
struct run_parser : x3::parser<run_parser> {
  using attribute_type = raw::Name;
  bool (*keep)(char);
  bool may_be_empty;
  constexpr run_parser(bool (*k)(char), bool empty) : keep(k), may_be_empty(empty) {}
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& attr) const {
    It j = first;
    while (j != last && keep(*j)) ++j;
    if (j == first && !may_be_empty) return false;
    raw::Name n;
    n.begin = first;
    n.end = j;
    x3::traits::move_to(n, attr);
    first = j;
    return true;
  }
};

// The rest of the text, when it is a file name ending in `.csv` (any case).
struct csv_file_parser : x3::parser<csv_file_parser> {
  using attribute_type = raw::Name;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& attr) const {
    if (last - first <= 4 || ast::lower(std::string_view(last - 4, 4)) != ".csv") return false;
    raw::Name n;
    n.begin = first;
    n.end = last;
    x3::traits::move_to(n, attr);
    first = last;
    return true;
  }
};

// Rule names that are whole sentences; a usage names the whole text.
constexpr char kRefUsage[] = "expected a variable name (x or x[system])";
constexpr char kPlotUsage[] = "expected a variable, or y(x) for a phase plot";
constexpr char kBlockUsage[] = "expected [NAME=]BLOCK[(ARG,...)] or [NAME=]FILE.csv";
constexpr char kNameAfterDollar[] = "expected a name after '$'";
constexpr char kCloseBrace[] = "'${' without '}'";

struct reference_id;
struct ref_whole_id : annotate_position {};
struct var_name_id : annotate_position {};
struct subscript_id;
struct system_name_id : annotate_position {};
struct close_bracket_id;
struct ref_end_id;
struct plot_item_id;
struct plot_y_id : annotate_position {};
struct plot_x_part_id;
struct plot_x_id : annotate_position {};
struct close_paren_id;
struct plot_end_id;
struct block_spec_id;
struct alias_part_id;
struct alias_id : annotate_position {};
struct block_body_id;
struct csv_file_id;
struct block_call_id;
struct block_type_id : annotate_position {};
struct block_args_id;
struct block_arg_id;
struct block_end_id;
struct word_template_id;
struct piece_id;
struct dollar_id : annotate_position {};
struct braced_id : annotate_position {};
struct braced_body_id;
struct braced_name_id;
struct close_brace_id;
struct plain_id : annotate_position {};
struct dollar_name_id;
struct literal_id : annotate_position {};

x3::rule<reference_id, raw::Ref> const reference = "a reference";
x3::rule<ref_whole_id, raw::Ref> const ref_whole = kRefUsage;
x3::rule<var_name_id, raw::Name> const var_name = "a variable name";
x3::rule<subscript_id, raw::Name> const subscript = "a system name";
x3::rule<system_name_id, raw::Name> const system_name = "a system name";
x3::rule<close_bracket_id> const close_bracket = "']'";
x3::rule<ref_end_id> const ref_end = kRefUsage;
x3::rule<plot_item_id, raw::PlotItem> const plot_item = "a plot item";
x3::rule<plot_y_id, raw::Ref> const plot_y = kPlotUsage;
x3::rule<plot_x_part_id, raw::Ref> const plot_x_part = "a variable name";
x3::rule<plot_x_id, raw::Ref> const plot_x = "a variable name";
x3::rule<close_paren_id> const close_paren = "')'";
x3::rule<plot_end_id> const plot_end = kPlotUsage;
x3::rule<block_spec_id, raw::BlockSpec> const block_spec = "a block";
x3::rule<alias_part_id, raw::Name> const alias_part = "a name";
x3::rule<alias_id, raw::Name> const alias = "a name";
x3::rule<block_body_id, raw::BlockBody> const block_body = kBlockUsage;
x3::rule<csv_file_id, raw::Name> const csv_file = "a .csv file";
x3::rule<block_call_id, raw::BlockCall> const block_call = "a block";
x3::rule<block_type_id, raw::Name> const block_type = "a block name";
x3::rule<block_args_id, std::vector<boost::optional<raw::Name>>> const block_args = "arguments";
x3::rule<block_arg_id, raw::Name> const block_arg = "an argument";
x3::rule<block_end_id> const block_end = kBlockUsage;
x3::rule<word_template_id, std::vector<raw::Piece>> const word_template = "a word";
x3::rule<piece_id, raw::Piece> const piece = "a word";
x3::rule<dollar_id, raw::Dollar> const dollar = "'$$'";
x3::rule<braced_id, raw::NameRef> const braced = "'${name}'";
x3::rule<braced_body_id, raw::Name> const braced_body = "a name";
x3::rule<braced_name_id, raw::Name> const braced_name = "a name";
x3::rule<close_brace_id> const close_brace = kCloseBrace;
x3::rule<plain_id, raw::NameRef> const plain = "'$name'";
x3::rule<dollar_name_id, raw::Name> const dollar_name = kNameAfterDollar;
x3::rule<literal_id, raw::Literal> const literal = "text";

// x or x[sys], as in expressions.
auto const ref_body = var_name >> -nested('[', x3::lit('['), subscript);

auto const reference_def = x3::expect[ref_whole] > ref_end;
auto const ref_whole_def = ref_body;
auto const var_name_def = name_parser(false);
auto const subscript_def = x3::expect[system_name] > close_bracket;
auto const system_name_def = name_parser(false);
auto const close_bracket_def = x3::lit(']');
auto const ref_end_def = x3::eoi;

auto const plot_item_def =
    x3::expect[plot_y] > -nested('(', x3::lit('('), plot_x_part) > plot_end;
auto const plot_y_def = ref_body;
auto const plot_x_part_def = x3::expect[plot_x] > close_paren;
auto const plot_x_def = ref_body;
auto const close_paren_def = x3::lit(')');
auto const plot_end_def = x3::eoi;

// The alias is a name before the first '='; a file takes the rest of the
// text, a block's arguments run up to ',' or ')'.
auto const block_spec_def = -alias_part > block_body > block_end;
auto const alias_part_def = alias >> '=';
auto const alias_def = name_parser(true);
auto const block_body_def = csv_file | block_call;
auto const csv_file_def = csv_file_parser{};
auto const block_call_def = block_type >> -nested('(', x3::lit('('), block_args);
auto const block_type_def = name_parser(true);
auto const block_args_def = (-block_arg % ',') > close_paren;
auto const block_arg_def = run_parser(in_block_arg, false);
auto const block_end_def = x3::eoi;

// `$$` before `${` before `$name`; every other byte is text.
auto const word_template_def = *piece >> x3::eoi;
auto const piece_def = dollar | braced | plain | literal;
auto const dollar_def = x3::omit[x3::lit("$$")];
auto const braced_def = nested('{', x3::lit("${"), braced_body);
auto const braced_body_def = braced_name > close_brace;
auto const braced_name_def = run_parser(not_brace, true);
auto const close_brace_def = x3::lit('}');
auto const plain_def = x3::lit('$') > dollar_name;
auto const dollar_name_def = run_parser(is_ident_char, false);
auto const literal_def = x3::omit[run_parser(not_dollar, false)];

BOOST_SPIRIT_DEFINE(reference, ref_whole, var_name, subscript, system_name, close_bracket, ref_end,
                    plot_item, plot_y, plot_x_part, plot_x, close_paren, plot_end, block_spec,
                    alias_part, alias, block_body, csv_file, block_call, block_type, block_args, block_arg,
                    block_end, word_template, piece, dollar, braced, braced_body, braced_name,
                    close_brace, plain, dollar_name, literal)

std::string quoted_whole(It begin, It last) {
  return concat("'", show(Token{Token::Punct, begin, last}), "'");
}

// An expectation failure as a sentence. A usage rule failed on the text as a
// whole, so its message quotes the whole text.
SyntaxError describe(std::string_view which, It where, const Source& source, It begin, It last,
                     const ParseState& state) {
  if (which == kRefUsage || which == kPlotUsage || which == kBlockUsage) {
    const Token t = token_at(where, last);
    if (where == begin && t.kind == Token::Ident && is_keyword(t.text()))
      return {where, concat("'", t.text(), "' is a keyword and cannot name a variable"),
              static_cast<uint32_t>(t.end - t.begin)};
    return {begin, concat(which, ", not ", quoted_whole(begin, last)),
            static_cast<uint32_t>(std::max<ptrdiff_t>(1, last - begin))};
  }
  if (which == kNameAfterDollar) return {where, std::string(which), 1};
  if (which == kCloseBrace) {
    const It at = state.open.empty() ? where : state.open.back().at;
    return {at, std::string(which), 2};
  }
  return describe_failure(which, where, {source, last, &state.open});
}

// Parses the whole of [begin, end) of `source` with `rule`, or reports.
template <typename Rule, typename Attr>
bool parse_whole(const SourcePtr& source, uint32_t begin, uint32_t end, const Rule& rule,
                 Attr& attr, Diagnostics& diags) {
  const std::string& text = source->text();
  end = std::min<uint32_t>(end, static_cast<uint32_t>(text.size()));
  begin = std::min(begin, end);
  const It first = text.data() + begin, last = text.data() + end;
  ParseState state;
  try {
    It i = first;
    if (!x3::parse(i, last, x3::with<source_tag>(*source)[x3::with<state_tag>(state)[rule]], attr))
      throw x3::expectation_failure<It>(first, x3::what(rule));
    return true;
  } catch (const x3::expectation_failure<It>& e) {
    report(diags, source, describe(e.which(), e.where(), *source, first, last, state));
  } catch (const SyntaxError& e) {
    report(diags, source, e);
  }
  return false;
}

struct PieceVisit {
  using result_type = ast::TemplatePiece;
  const Converter& c;
  ast::TemplatePiece text(const raw::Pos& p, std::string t) const {
    ast::TemplatePiece out;
    out.text = std::move(t);
    out.offset = c.offset(p.begin);
    out.end = c.offset(p.end);
    return out;
  }
  ast::TemplatePiece operator()(const raw::Literal& l) const {
    return text(l, std::string(l.begin, l.end));
  }
  ast::TemplatePiece operator()(const raw::Dollar& d) const { return text(d, "$"); }
  ast::TemplatePiece operator()(const raw::NameRef& r) const {
    if (r.name.begin == r.name.end) throw SyntaxError{r.name.begin, kNameAfterDollar, 1};
    ast::TemplatePiece out;
    out.kind = ast::TemplatePiece::Kind::Name;
    out.name = c.name(r.name);
    out.offset = c.offset(r.begin);
    out.end = c.offset(r.end);
    return out;
  }
};

}  // namespace
}  // namespace detail

using namespace detail;

std::optional<ast::Ref> parse_reference(const SourcePtr& source, uint32_t begin, uint32_t end,
                                        Diagnostics& diags) {
  raw::Ref r;
  if (!parse_whole(source, begin, end, reference, r, diags)) return std::nullopt;
  return Converter(*source).ref(r);
}

std::optional<ast::PlotItem> parse_plot_item(const SourcePtr& source, uint32_t begin,
                                             uint32_t end, Diagnostics& diags) {
  raw::PlotItem p;
  if (!parse_whole(source, begin, end, plot_item, p, diags)) return std::nullopt;
  const Converter c(*source);
  ast::PlotItem out;
  out.y = c.ref(p.y);
  if (p.x) out.x = c.ref(*p.x);
  return out;
}

std::optional<ast::BlockSpec> parse_block_spec(const SourcePtr& source, uint32_t begin,
                                               uint32_t end, Diagnostics& diags) {
  raw::BlockSpec s;
  if (!parse_whole(source, begin, end, block_spec, s, diags)) return std::nullopt;
  const Converter c(*source);
  ast::BlockSpec out;
  if (s.alias) {
    const raw::Name& a = *s.alias;
    const std::string_view text(a.begin, static_cast<size_t>(a.end - a.begin));
    if (is_keyword(text)) {
      report(diags, source,
             {a.begin, concat("'", text, "' is a keyword and cannot name a system"),
              static_cast<uint32_t>(text.size())});
      return std::nullopt;
    }
    out.alias = c.name(a);
  }
  auto text_of = [&](const raw::Name& n) {
    return ast::Text{std::string(n.begin, n.end), c.offset(n.begin), c.offset(n.end)};
  };
  if (const auto* file = boost::get<raw::Name>(&s.body.get())) {
    out.kind = ast::BlockSpec::Kind::File;
    out.file = text_of(*file);
  } else {
    const raw::BlockCall& call = boost::get<raw::BlockCall>(s.body.get());
    out.type = c.name(call.type);
    out.parenthesised = call.args.has_value();
    // Blanks around an argument are not part of it (`springbeam(2, a)`);
    // one of blanks only is an empty argument, dropped like `arm(a,,b)`'s.
    auto blank = [](char ch) { return ch == ' ' || ch == '\t'; };
    if (call.args)
      for (boost::optional<raw::Name> a : *call.args) {
        if (!a) continue;
        while (a->begin != a->end && blank(*a->begin)) ++a->begin;
        while (a->end != a->begin && blank(*(a->end - 1))) --a->end;
        if (a->begin != a->end) out.args.push_back(text_of(*a));
      }
  }
  return out;
}

std::optional<ast::WordTemplate> parse_word_template(const SourcePtr& source, uint32_t begin,
                                                     uint32_t end, Diagnostics& diags) {
  std::vector<raw::Piece> pieces;
  if (!parse_whole(source, begin, end, word_template, pieces, diags)) return std::nullopt;
  const Converter c(*source);
  ast::WordTemplate out;
  try {
    for (const raw::Piece& p : pieces) {
      ast::TemplatePiece piece = p.apply_visitor(PieceVisit{c});
      // Adjacent text is one piece.
      if (piece.kind == ast::TemplatePiece::Kind::Text && !out.pieces.empty() &&
          out.pieces.back().kind == ast::TemplatePiece::Kind::Text) {
        out.pieces.back().text += piece.text;
        out.pieces.back().end = piece.end;
      } else {
        out.pieces.push_back(std::move(piece));
      }
    }
  } catch (const SyntaxError& e) {
    report(diags, source, e);
    return std::nullopt;
  }
  return out;
}

}  // namespace clyde
