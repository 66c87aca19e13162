// System files: the statement grammar (one logical line at a time) and the
// driver that groups lines into systems and recovers from errors line by line.
#include <algorithm>
#include <optional>

#include "lang/parse.hpp"
#include "lang/x3_parsers.hpp"

namespace clyde {

namespace detail {
namespace {

using ast::DeclKind;
using ast::SystemKind;

// INITIAL / SORT alone: sets raw::SectionMark (its own place included).
struct section_parser : x3::parser<section_parser> {
  using attribute_type = raw::SectionMark;
  template <typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    It i = first;
    x3::skip_over(i, last, ctx);
    raw::SectionMark m;
    m.begin = i;
    if (match_keyword(i, last, "initial")) {
      m.starts = ast::Section::Initial;
      m.end = i + 7;
    } else if (match_keyword(i, last, "sort")) {
      m.starts = ast::Section::Dynamic;
      m.end = i + 4;
    } else {
      return false;
    }
    first = m.end;
    x3::traits::move_to(m, attr);
    return true;
  }
};

struct header_id : annotate_position {};
struct header_after_kind_id;
struct system_kind_id;
struct system_kw_id;
struct system_name_id : annotate_position {};
struct end_of_header_id;
struct end_line_id;
struct end_of_end_id;
struct statement_line_id;
struct statement_id;
struct declaration_id : annotate_position {};
struct decl_kind_id;
struct names_id;
struct name_id : annotate_position {};
struct section_mark_id : annotate_position {};
struct definition_id : annotate_position {};
struct target_id : annotate_position {};
struct subscript_id;
struct close_bracket_id;
struct def_op_id;
struct expression_id;  // the expression records its own place
struct end_of_statement_id;
struct when_id : annotate_position {};
struct condition_id;
struct when_then_id;
struct resets_id;
struct reset_id : annotate_position {};
struct reset_op_id;

x3::rule<header_id, raw::Header> const header = "a system header";
x3::rule<header_after_kind_id, raw::Name> const header_after_kind = "a system header";
x3::rule<system_kind_id, SystemKind> const system_kind = "CONTINUOUS, DISCRETE or CONNECTING";
x3::rule<system_kw_id> const system_kw = "'SYSTEM'";
x3::rule<system_name_id, raw::Name> const system_name = "a system name";
x3::rule<end_of_header_id> const end_of_header = "end of header";
x3::rule<end_line_id> const end_line = "'END'";
x3::rule<end_of_end_id> const end_of_end = "end of END";
x3::rule<statement_line_id, raw::Statement> const statement_line = "a statement";
x3::rule<statement_id, raw::Statement> const statement = "a statement";
x3::rule<declaration_id, raw::Declaration> const declaration = "a declaration";
x3::rule<decl_kind_id, DeclKind> const decl_kind = "a declaration";
x3::rule<names_id, std::vector<raw::Name>> const names = "a name";
x3::rule<name_id, raw::Name> const name = "a name";
x3::rule<section_mark_id, raw::SectionMark> const section_mark = "INITIAL or SORT";
x3::rule<definition_id, raw::Definition> const definition = "a statement";
x3::rule<target_id, raw::Ref> const target = "a name";
x3::rule<subscript_id, raw::Name> const subscript = "a system name";
x3::rule<close_bracket_id> const close_bracket = "']'";
x3::rule<def_op_id, char> const def_op = "'=' or ':'";
x3::rule<expression_id, raw::Operand> const expression = "an expression";
x3::rule<end_of_statement_id> const end_of_statement = "end of statement";
x3::rule<when_id, raw::When> const when_statement = "a WHEN statement";
x3::rule<condition_id, raw::Operand> const condition = "a condition";
x3::rule<when_then_id> const when_then = "'THEN' of WHEN";
x3::rule<resets_id, std::vector<raw::Reset>> const resets = "a state to reset";
x3::rule<reset_id, raw::Reset> const reset = "a state to reset";
x3::rule<reset_op_id> const reset_op = "'='";

auto const header_def = system_kind > system_kw > system_name > end_of_header;
// The rest of a header whose first word is misspelt.
auto const header_after_kind_def = system_kw > system_name > end_of_header;
auto const system_kind_def = (kw("continuous") >> x3::attr(SystemKind::Continuous)) |
                             (kw("discrete") >> x3::attr(SystemKind::Discrete)) |
                             (kw("connecting") >> x3::attr(SystemKind::Connecting));
auto const system_kw_def = kw("system");
auto const system_name_def = name_parser(false);
auto const end_of_header_def = x3::eoi;
auto const end_line_def = kw("end") > end_of_end;
auto const end_of_end_def = x3::eoi;

auto const statement_line_def = statement > end_of_statement;
auto const statement_def = declaration | section_mark | when_statement | definition;
auto const declaration_def = decl_kind > names;
auto const decl_kind_def = (kw("input") >> x3::attr(DeclKind::Input)) |
                           (kw("output") >> x3::attr(DeclKind::Output)) |
                           (kw("state") >> x3::attr(DeclKind::State)) |
                           (kw("der") >> x3::attr(DeclKind::Der)) |
                           (kw("new") >> x3::attr(DeclKind::New)) |
                           (kw("time") >> x3::attr(DeclKind::Time)) |
                           (kw("tsamp") >> x3::attr(DeclKind::Tsamp));
auto const names_def = +name;
auto const name_def = name_parser(false);
auto const section_mark_def = section_parser{};
auto const definition_def = target > def_op > expression;
auto const target_def = name >> -nested('[', x3::lit('['), subscript);
auto const subscript_def = x3::expect[system_name] > close_bracket;
auto const close_bracket_def = x3::lit(']');
auto const def_op_def = (x3::char_('=') >> !x3::lit('=')) | x3::char_(':');
auto const expression_def = expression_parser{};
auto const end_of_statement_def = x3::eoi;
// WHEN h < 0 THEN v = -e*v, h = 0: the condition ends where THEN begins
// (THEN continues no expression), each value where a ',' follows it.
auto const when_statement_def = kw("when") > condition > when_then > resets;
auto const condition_def = expression_parser{};
auto const when_then_def = kw("then");
auto const resets_def = reset >> *(x3::lit(',') > reset);
auto const reset_def = target > reset_op > expression;
auto const reset_op_def = x3::lit('=') >> !x3::lit('=');

BOOST_SPIRIT_DEFINE(header, header_after_kind, system_kind, system_kw, system_name,
                    end_of_header, end_line, end_of_end, statement_line, statement, declaration,
                    decl_kind, names, name, section_mark, definition, target, subscript,
                    close_bracket, def_op, expression, end_of_statement, when_statement,
                    condition, when_then, resets, reset, reset_op)

// ---- logical lines ---------------------------------------------------------

// A statement: from its first token to the end of the last physical line it
// covers. It goes on to the next line while a parenthesis or bracket is open
// or the line ends with an operator, '=', ':', ',', IF, THEN, ELSE or NOT.
struct Line {
  It begin;
  It end;
};

It line_end(It p, It end) {
  while (p != end && !is_line_end(*p)) ++p;
  return p;
}

It next_line(It eol, It end) {
  if (eol == end) return end;
  if (*eol == '\r' && eol + 1 != end && eol[1] == '\n') return eol + 2;
  return eol + 1;
}

bool continues(const Token& t) {
  if (t.kind == Token::Ident) {
    for (const char* k : {"if", "then", "else", "not", "and", "or"})
      if (match_keyword(t.begin, t.end, k)) return true;
    return false;
  }
  if (t.kind != Token::Punct) return false;
  static const std::string_view ops[] = {"+", "-",  "*",  "/",  "^", "**", "<", "<=", ">",
                                         ">=", "==", "<>", "=", ":", ",",  "(", "["};
  for (std::string_view op : ops)
    if (t.text() == op) return true;
  return false;
}

struct Scan {
  int depth = 0;
  bool open_end = false;  // the last token asks for more
  bool reset_next = false;  // the last token is ',' or THEN: in a WHEN, a reset follows
};

void scan(It p, It end, Scan& s) {
  for (p = skip_space(p, end, false); p != end; p = skip_space(p, end, false)) {
    const Token t = token_at(p, end);
    if (t.kind == Token::Punct && (*p == '(' || *p == '[')) ++s.depth;
    if (t.kind == Token::Punct && (*p == ')' || *p == ']') && s.depth > 0) --s.depth;
    s.open_end = continues(t);
    s.reset_next = (t.kind == Token::Punct && t.text() == ",") ||
                   (t.kind == Token::Ident && match_keyword(t.begin, t.end, "then"));
    p = t.end;
  }
}

// A line that can only begin a statement of its own (a declaration, END,
// `name =`, `name:`) is never taken as the continuation of an unfinished one;
// the unfinished one is then reported where it stops. The one exception is
// the next reset of a WHEN whose line ends with ',' or THEN.
bool starts_statement(It p, It end) {
  const Token t = token_at(p, end);
  if (t.kind != Token::Ident) return false;
  if (is_keyword(t.text())) return is_structural_keyword(t.text());
  It q = skip_space(t.end, end, false);
  if (q != end && *q == '[') {
    while (q != end && *q != ']') ++q;
    if (q == end) return false;
    q = skip_space(q + 1, end, false);
  }
  const Token u = token_at(q, end);
  return u.kind == Token::Punct && (u.text() == "=" || u.text() == ":");
}

std::vector<Line> logical_lines(It text, It end) {
  std::vector<Line> lines;
  It p = text;
  while (p != end) {
    const It eol = line_end(p, end);
    const It first = skip_space(p, eol, false);
    if (first == eol) {
      p = next_line(eol, end);
      continue;
    }
    Line line{first, eol};
    const bool when_line = match_keyword(first, eol, "when");
    Scan s;
    scan(first, eol, s);
    p = next_line(eol, end);
    while ((s.depth > 0 || s.open_end) && p != end) {
      It q = p, q_eol = line_end(q, end), q_first = skip_space(q, q_eol, false);
      while (q_first == q_eol && q_eol != end) {
        q = next_line(q_eol, end);
        q_eol = line_end(q, end);
        q_first = skip_space(q, q_eol, false);
      }
      const bool next_reset = when_line && s.reset_next &&
                              !is_keyword(token_at(q_first, q_eol).text());
      if (q_first == q_eol || (starts_statement(q_first, q_eol) && !next_reset)) break;
      line.end = q_eol;
      scan(q_first, q_eol, s);
      p = next_line(q_eol, end);
    }
    lines.push_back(line);
  }
  return lines;
}

// ---- misspelt keywords -----------------------------------------------------

bool is_system_kind(const Token& t) {
  return t.kind == Token::Ident && (match_keyword(t.begin, t.end, "continuous") ||
                                    match_keyword(t.begin, t.end, "discrete") ||
                                    match_keyword(t.begin, t.end, "connecting"));
}

std::string_view nearest_system_kind(const Token& t) {
  return nearest_keyword(t.text(), {"continuous", "discrete", "connecting"});
}

// `CONTINOUS SYSTEM s`, `CONT SYSTEM s`, `Continous s`: the first word of
// [p, end) was meant as CONTINUOUS, DISCRETE or CONNECTING, because SYSTEM
// follows it or, unless `only_before_system`, because it is near one of them.
bool misspelt_header(It p, It end, bool only_before_system) {
  const Token t = token_at(p, end);
  if (t.kind != Token::Ident || is_keyword(t.text())) return false;
  const It q = skip_space(t.end, end, false);
  if (match_keyword(q, end, "system")) return true;
  return !only_before_system && !nearest_system_kind(t).empty();
}

// The declaration keywords, for suggestions.
const std::initializer_list<std::string_view> kDeclarationWords = {
    "input", "output", "state", "der", "new", "time", "tsamp"};

// A line shaped like a declaration whose first word is not a keyword
// (`STATES x y`, `INPUTT u, v`, `SORTD`): a word, then only names (and
// commas), no '='. None when the line is not so shaped, or when it is one word
// near no keyword (an assignment cut short: `x`).
struct Misspelt {
  Token word;
  std::string_view meant;  // the nearest keyword, or empty
  bool has_names = false;
};

std::optional<Misspelt> misspelt_declaration(It begin, It end) {
  Misspelt m;
  m.word = token_at(begin, end);
  if (m.word.kind != Token::Ident || is_keyword(m.word.text())) return std::nullopt;
  for (It p = skip_space(m.word.end, end, true); p != end; p = skip_space(p, end, true)) {
    const Token t = token_at(p, end);
    if (t.kind == Token::Ident) {
      m.has_names = true;
    } else if (!(t.kind == Token::Punct && t.text() == ",")) {
      return std::nullopt;
    }
    p = t.end;
  }
  m.meant = m.has_names
                ? nearest_keyword(m.word.text(), kDeclarationWords)
                : nearest_keyword(m.word.text(), {"input", "output", "state", "der", "new", "time",
                                                  "tsamp", "initial", "sort", "end"});
  if (!m.has_names && m.meant.empty()) return std::nullopt;
  return m;
}

std::string misspelt_message(const Misspelt& m) {
  const bool declaration =
      m.has_names || std::find(kDeclarationWords.begin(), kDeclarationWords.end(), m.meant) !=
                         kDeclarationWords.end();
  std::string s = concat(declaration ? "unknown declaration '" : "unknown keyword '",
                         show(m.word), "'");
  if (!m.meant.empty()) return concat(s, " (did you mean ", upper(m.meant), "?)");
  return concat(s, " (a declaration is INPUT, OUTPUT, STATE, DER, NEW, TIME or TSAMP)");
}

// ---- the driver ------------------------------------------------------------

std::string kind_text(SystemKind k) {
  switch (k) {
    case SystemKind::Continuous: return "CONTINUOUS SYSTEM";
    case SystemKind::Discrete: return "DISCRETE SYSTEM";
    case SystemKind::Connecting: return "CONNECTING SYSTEM";
  }
  return "SYSTEM";
}

class SystemFileParser {
 public:
  SystemFileParser(const SourcePtr& source, Diagnostics& diags)
      : source_(source), diags_(diags), convert_(*source) {
    out_.source = source;
  }

  ast::SystemFile run() {
    const std::string& text = source_->text();
    const It begin = text.data(), end = begin + text.size();
    enum class Mode { Outside, Body, Skip } mode = Mode::Outside;
    const std::vector<Line> lines = logical_lines(begin, end);
    if (lines.empty()) empty_file();
    for (const Line& line : lines) {
      const Token first = token_at(line.begin, line.end);
      // Inside a system a misspelt header needs its SYSTEM to be told from a
      // statement.
      const bool is_header =
          is_system_kind(first) || misspelt_header(line.begin, line.end, mode == Mode::Body);
      const bool is_end =
          first.kind == Token::Ident && match_keyword(first.begin, first.end, "end");
      if (mode == Mode::Body) {
        if (keyword_as_target(line)) continue;
        if (is_end) {
          close(line);
          mode = Mode::Outside;
          continue;
        }
        if (is_header) {
          missing_end(first.begin);
          mode = open(line) ? Mode::Body : Mode::Skip;
          continue;
        }
        if (statement(line) == "end") {
          // `ENDD`, reported: the system ends here, unloaded.
          current_.reset();
          mode = Mode::Outside;
        }
        continue;
      }
      if (mode == Mode::Skip && !is_header) {
        if (is_end) mode = Mode::Outside;
        continue;
      }
      if (is_header) {
        mode = open(line) ? Mode::Body : Mode::Skip;
        continue;
      }
      error({first.begin,
             first.kind == Token::Bad
                 ? unexpected(first)
                 : "expected CONTINUOUS SYSTEM, DISCRETE SYSTEM or CONNECTING SYSTEM",
             length(first)});
      mode = is_end ? Mode::Outside : Mode::Skip;
    }
    if (mode == Mode::Body) {
      // At the end of the last line that has anything on it.
      It e = end;
      while (e != begin && (is_blank(e[-1]) || is_line_end(e[-1]))) --e;
      missing_end(e);
    }
    return std::move(out_);
  }

 private:
  struct Open {
    ast::System system;
    std::string header;  // "CONTINUOUS SYSTEM", or a misspelt kind as typed
    bool failed = false;
    bool initial = false;  // between INITIAL and SORT
  };

  // A file of nothing but blanks and comments.
  void empty_file() {
    const std::string& text = source_->text();
    const bool blank = std::all_of(text.begin(), text.end(),
                                   [](char c) { return is_blank(c) || is_line_end(c); });
    const std::string what = concat("'", source_->name(), "'");
    diags_.error(source_, 0,
                 blank ? concat(what, " is empty") : concat(what, " holds only comments"));
  }

  static uint32_t length(const Token& t) {
    return static_cast<uint32_t>(std::max<ptrdiff_t>(1, t.end - t.begin));
  }

  void error(const SyntaxError& e) {
    report(diags_, source_, e);
    if (current_) current_->failed = true;
  }

  // Runs `rule` over the whole line. Returns false after reporting, or with
  // `matched` false when the rule did not even start.
  template <typename Rule, typename Attr>
  bool parse(const Rule& rule, const Line& line, Attr& attr, bool& matched) {
    ParseState state;
    It i = line.begin;
    matched = true;
    try {
      if (x3::phrase_parse(i, line.end,
                           x3::with<source_tag>(*source_)[x3::with<state_tag>(state)[rule]],
                           skipper, attr))
        return true;
      matched = false;
    } catch (const x3::expectation_failure<It>& e) {
      error(describe_failure(e.which(), e.where(), {*source_, line.end, &state.open}));
    } catch (const SyntaxError& e) {
      error(e);
    }
    return false;
  }

  bool open(const Line& line) {
    current_.reset();
    const Token first = token_at(line.begin, line.end);
    if (!is_system_kind(first)) return open_misspelt(line, first);
    raw::Header h;
    bool matched;
    if (!parse(header, line, h, matched)) return false;
    current_ = Open{};
    current_->system.kind = h.kind;
    current_->system.name = convert_.name(h.name);
    current_->system.offset = convert_.offset(line.begin);
    current_->header = kind_text(h.kind);
    return true;
  }

  // `CONTINOUS SYSTEM s`: reported, and the body still parsed (so that its
  // errors come in the same run), but the system is not kept.
  bool open_misspelt(const Line& line, const Token& kind) {
    const std::string_view meant = nearest_system_kind(kind);
    error({kind.begin,
           concat("unknown system kind '", show(kind), "'",
                  meant.empty() ? std::string(" (a system is CONTINUOUS, DISCRETE or CONNECTING)")
                                : concat(" (did you mean ", upper(meant), "?)")),
           length(kind)});
    raw::Name name;
    bool matched;
    if (!parse(header_after_kind, Line{kind.end, line.end}, name, matched)) return false;
    current_ = Open{};
    current_->system.name = convert_.name(name);
    current_->system.offset = convert_.offset(line.begin);
    current_->header = concat(show(kind), " SYSTEM");
    current_->failed = true;
    return true;
  }

  void close(const Line& line) {
    bool matched;
    x3::unused_type none;
    if (!parse(end_line, line, none, matched) && !matched) current_->failed = true;
    current_->system.end_offset = convert_.offset(line.begin);
    if (!current_->failed) out_.systems.push_back(std::move(current_->system));
    current_.reset();
  }

  void missing_end(It at) {
    const ast::System& s = current_->system;
    const int line = source_->locate(s.offset).line;
    std::string message = concat("'END' expected (to close '", current_->header, " ",
                                 s.name.text, "' at line ", std::to_string(line), ")");
    current_.reset();  // s dies here
    error({at, std::move(message), 1});
  }

  // `new = 1`, `end: 2`: a reserved word where a statement names its target.
  bool keyword_as_target(const Line& line) {
    const Token t = token_at(line.begin, line.end);
    if (t.kind != Token::Ident || !is_keyword(t.text())) return false;
    const Token u = token_at(skip_space(t.end, line.end, true), line.end);
    if (u.kind != Token::Punct || !(u.text() == "=" || u.text() == ":" || u.text() == "["))
      return false;
    error({t.begin, concat("'", show(t), "' is a keyword and cannot name a variable"), length(t)});
    return true;
  }

  // Returns the keyword a misspelt declaration-shaped line was taken for
  // ("end" for `ENDD`), else empty.
  std::string_view statement(const Line& line) {
    if (const auto m = misspelt_declaration(line.begin, line.end)) {
      error({m->word.begin, misspelt_message(*m), length(m->word)});
      return m->meant;
    }
    raw::Statement st;
    bool matched;
    if (!parse(statement_line, line, st, matched)) {
      if (!matched) {
        const Token t = token_at(line.begin, line.end);
        std::string m = t.kind == Token::Bad
                            ? unexpected(t)
                            : concat(unexpected(t), " at the start of a statement");
        // `+ b` under `x = a`: the user meant to continue the line above.
        if (t.kind == Token::Punct && continues(t) && t.text() != "(" && t.text() != "[")
          m += " (to continue the line above, end it with the operator)";
        error({t.begin, std::move(m), length(t)});
      }
      return {};
    }
    try {
      st.apply_visitor(Add{*this});
    } catch (const SyntaxError& e) {
      error(e);
    }
    return {};
  }

  struct Add {
    using result_type = void;
    SystemFileParser& p;
    void operator()(const raw::Declaration& d) const {
      ast::Declaration out;
      out.kind = d.kind;
      out.offset = p.convert_.offset(d.begin);
      if ((d.kind == DeclKind::Time || d.kind == DeclKind::Tsamp) && d.names.size() > 1) {
        const raw::Name& extra = d.names[1];
        throw SyntaxError{extra.begin,
                          concat("'", d.kind == DeclKind::Time ? "TIME" : "TSAMP",
                                 "' declares exactly one name"),
                          static_cast<uint32_t>(extra.end - extra.begin)};
      }
      for (const raw::Name& n : d.names) out.names.push_back(p.convert_.name(n));
      p.current_->system.declarations.push_back(std::move(out));
    }
    void operator()(const raw::SectionMark& m) const {
      p.current_->initial = m.starts == ast::Section::Initial;
      p.current_->system.sections.push_back({m.starts, p.convert_.offset(m.begin)});
    }
    void operator()(const raw::Definition& d) const {
      ast::System& sys = p.current_->system;
      if (d.op == ':') {
        if (d.target.system) {
          throw SyntaxError{
              d.target.begin,
              concat("'", std::string_view(d.target.begin, d.target.end - d.target.begin),
                     "' belongs to another system; give its value there as '",
                     std::string_view(d.target.name.begin, d.target.name.end - d.target.name.begin),
                     ": ...'"),
              static_cast<uint32_t>(d.target.end - d.target.begin)};
        }
        ast::ValueDef v;
        v.name = p.convert_.name(d.target.name);
        v.value = std::move(*p.convert_.expr(d.value));
        v.offset = p.convert_.offset(d.begin);
        sys.values.push_back(std::move(v));
        return;
      }
      ast::Assignment a;
      a.target = p.convert_.ref(d.target);
      a.value = std::move(*p.convert_.expr(d.value));
      a.section = p.current_->initial ? ast::Section::Initial : ast::Section::Dynamic;
      a.offset = p.convert_.offset(d.begin);
      sys.assignments.push_back(std::move(a));
    }
    void operator()(const raw::When& w) const {
      ast::When out;
      out.offset = p.convert_.offset(w.begin);
      out.condition = std::move(*p.convert_.expr(w.condition));
      out.section = p.current_->initial ? ast::Section::Initial : ast::Section::Dynamic;
      for (const raw::Reset& r : w.resets) {
        ast::Reset reset;
        reset.target = p.convert_.ref(r.target);
        reset.value = std::move(*p.convert_.expr(r.value));
        reset.offset = p.convert_.offset(r.target.begin);
        out.resets.push_back(std::move(reset));
      }
      p.current_->system.whens.push_back(std::move(out));
    }
  };

  SourcePtr source_;
  Diagnostics& diags_;
  Converter convert_;
  ast::SystemFile out_;
  std::optional<Open> current_;
};

}  // namespace
}  // namespace detail

ast::SystemFile parse_system_file(const SourcePtr& source, Diagnostics& diags) {
  using namespace detail;
  const std::string& text = source->text();
  if (!may_nest_deeply(text.data(), text.data() + text.size()))
    return SystemFileParser(source, diags).run();
  ast::SystemFile file;
  run_on_large_stack([&] { file = SystemFileParser(source, diags).run(); });
  return file;
}

FileStart file_start(const Source& source) {
  using namespace detail;
  const std::string& text = source.text();
  const It end = text.data() + text.size();
  const It p = skip_space(text.data(), end, true);
  if (p == end) return FileStart::Empty;
  const It eol = line_end(p, end);
  if (is_system_kind(token_at(p, eol))) return FileStart::System;
  if (misspelt_header(p, eol, false)) return FileStart::MisspeltSystem;
  return FileStart::Other;
}

bool looks_like_system_file(const Source& source) {
  return file_start(source) == FileStart::System;
}

}  // namespace clyde
