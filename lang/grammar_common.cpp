#include "lang/grammar_common.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>

#include <pthread.h>

#include "lang/edit_distance.hpp"

#include "lang/ast.hpp"

namespace clyde::detail {

namespace {

constexpr std::array<std::string_view, 21> kKeywords = {
    "continuous", "discrete", "connecting", "system", "input", "output", "state",
    "der",        "new",      "time",       "tsamp",  "initial", "sort", "end",
    "when",       "if",       "then",       "else",   "and",   "or",    "not"};

bool equal_lower(std::string_view text, std::string_view lower_word) {
  if (text.size() != lower_word.size()) return false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lower_word[i]) return false;
  }
  return true;
}

std::string_view two_char_ops[] = {"**", "<=", ">=", "==", "<>"};

// The text of the token that ends at `e` (blanks before `e` ignored), for
// "after '+'"; `x[sys]` counts as one token.
std::string prev_token(It floor, It e) {
  while (e > floor && (is_blank(e[-1]) || is_line_end(e[-1]))) --e;
  if (e == floor) return "";
  It b = e - 1;
  auto ident_back = [&](It from) {
    while (from > floor && (is_ident_char(from[-1]) || from[-1] == '.')) --from;
    return from;
  };
  if (is_ident_char(*b) || *b == '.') {
    b = ident_back(e);
  } else if (*b == ']') {
    It open = b;
    while (open > floor && *open != '[' && !is_line_end(*open)) --open;
    if (*open == '[') b = ident_back(open);
  } else if (e - floor >= 2) {
    const std::string_view two(e - 2, 2);
    if (std::find(std::begin(two_char_ops), std::end(two_char_ops), two) !=
        std::end(two_char_ops))
      b = e - 2;
  }
  Token t{Token::Punct, b, e};
  if (e - b == 1 && is_bad_char(*b)) t.kind = Token::Bad;
  return show(t);
}

std::string where_opened(const FailureContext& fc, It opener, It caret) {
  const It base = fc.source.text().data();
  const LineColumn at = fc.source.locate(static_cast<uint32_t>(opener - base));
  const LineColumn now = fc.source.locate(static_cast<uint32_t>(caret - base));
  if (at.line == now.line) return concat("at column ", std::to_string(at.column));
  return concat("at line ", std::to_string(at.line), ", column ", std::to_string(at.column));
}

const Opener* find_opener(const FailureContext& fc, char kind) {
  if (!fc.open) return nullptr;
  for (auto it = fc.open->rbegin(); it != fc.open->rend(); ++it)
    if (it->kind == kind) return &*it;
  return nullptr;
}

}  // namespace

bool is_keyword(std::string_view word) {
  for (std::string_view k : kKeywords)
    if (!k.empty() && equal_lower(word, k)) return true;
  return false;
}

bool is_structural_keyword(std::string_view word) {
  if (!is_keyword(word)) return false;
  for (std::string_view k : {"if", "then", "else", "and", "or", "not"})
    if (equal_lower(word, k)) return false;
  return true;
}

std::string_view nearest_keyword(std::string_view typed,
                                 std::initializer_list<std::string_view> words) {
  if (typed.size() > 64) return {};  // nobody mistypes 64 letters
  std::string_view best;
  size_t best_distance = 0;
  for (std::string_view w : words) {
    const size_t d = edit_distance(typed, w);
    const size_t limit = std::max<size_t>(1, std::max(typed.size(), w.size()) / 3);
    if (d == 0 || d > limit) continue;
    if (best.empty() || d < best_distance) {
      best = w;
      best_distance = d;
    }
  }
  return best;
}

std::string upper(std::string_view word) {
  std::string s(word);
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

bool match_keyword(It p, It end, std::string_view word) {
  if (static_cast<size_t>(end - p) < word.size()) return false;
  if (!equal_lower(std::string_view(p, word.size()), word)) return false;
  return p + word.size() == end || !is_ident_char(p[word.size()]);
}

It skip_space(It p, It end, bool newlines) {
  while (p != end) {
    if (is_blank(*p)) {
      ++p;
    } else if (*p == '"') {
      while (p != end && !is_line_end(*p)) ++p;
    } else if (newlines && is_line_end(*p)) {
      ++p;
    } else {
      break;
    }
  }
  return p;
}

Token token_at(It p, It end) {
  if (p == end) return {Token::End, p, p};
  It q = p;
  if (is_bad_char(*p)) return {Token::Bad, p, p + 1};
  if (is_ident_start(*p)) {
    while (q != end && is_ident_char(*q)) ++q;
    return {Token::Ident, p, q};
  }
  if (is_digit(*p) || (*p == '.' && p + 1 != end && is_digit(p[1]))) {
    while (q != end && is_digit(*q)) ++q;
    if (q != end && *q == '.') ++q;
    while (q != end && is_digit(*q)) ++q;
    if (q != end && (*q == 'e' || *q == 'E')) {
      It r = q + 1;
      if (r != end && (*r == '+' || *r == '-')) ++r;
      if (r != end && is_digit(*r)) {
        q = r;
        while (q != end && is_digit(*q)) ++q;
      }
    }
    // "2x" and "1.5.3" are shown whole.
    while (q != end && (is_ident_char(*q) || *q == '.')) ++q;
    return {Token::Number, p, q};
  }
  if (end - p >= 2) {
    const std::string_view two(p, 2);
    for (std::string_view op : two_char_ops)
      if (two == op) return {Token::Punct, p, p + 2};
  }
  return {Token::Punct, p, p + 1};
}

std::string show_byte(char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
  return buf;
}

std::string show(const Token& t) {
  if (t.kind == Token::Bad) return show_byte(*t.begin);
  std::string_view s = t.text();
  if (s.size() > 40) return std::string(s.substr(0, 37)) + "...";
  return std::string(s);
}

std::string unexpected(const Token& t) {
  if (t.kind == Token::Bad) return concat("unexpected character '", show(t), "'");
  if (t.kind == Token::End) return "unexpected end of line";
  return concat("unexpected '", show(t), "'");
}

std::string keyword_as_name(const Token& t, std::string_view what) {
  if (t.kind != Token::Ident || !is_structural_keyword(t.text())) return "";
  std::string m = "'";
  m += show(t);
  m += "' is a keyword and cannot name ";
  m += what;
  return m;
}

bool may_nest_deeply(It p, It end) {
  // Parser recursion grows with open parentheses and brackets and with IFs
  // (nested through ELSE IF without parentheses). Unary operators and
  // operator chains are parsed in loops.
  constexpr int kInlineLevels = 16;
  int depth = 0, ifs = 0;
  while (p != end) {
    const char c = *p;
    if (is_ident_start(c)) {
      It q = p;
      while (q != end && is_ident_char(*q)) ++q;
      if (q - p == 2 && match_keyword(p, q, "if") && depth + ++ifs > kInlineLevels) return true;
      p = q;
      continue;
    }
    if (c == '(' || c == '[') {
      if (++depth + ifs > kInlineLevels) return true;
    } else if ((c == ')' || c == ']') && depth > 0) {
      --depth;
    }
    ++p;
  }
  return false;
}

namespace {

struct StackJob {
  const std::function<void()>* f;
  std::exception_ptr error;
};

void* run_job(void* arg) {
  auto* job = static_cast<StackJob*>(arg);
  try {
    (*job->f)();
  } catch (...) {
    job->error = std::current_exception();
  }
  return nullptr;
}

}  // namespace

void run_on_large_stack(const std::function<void()>& f) {
  StackJob job{&f, nullptr};
  pthread_attr_t attr;
  pthread_t thread;
  bool started = false;
  if (pthread_attr_init(&attr) == 0) {
    started = pthread_attr_setstacksize(&attr, size_t{64} << 20) == 0 &&
              pthread_create(&thread, &attr, run_job, &job) == 0;
    pthread_attr_destroy(&attr);
  }
  if (!started) {
    f();
    return;
  }
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

void report(Diagnostics& diags, const SourcePtr& source, const SyntaxError& e) {
  diags.error(source, static_cast<uint32_t>(e.at - source->text().data()), e.message, e.length);
}

SyntaxError too_deep(It at) {
  return {
      at,
      concat("expression nested too deeply (more than ", std::to_string(kMaxNesting), " levels)"),
      1};
}

SyntaxError describe_failure(std::string_view which, It where, const FailureContext& fc) {
  const It base = fc.source.text().data();
  It caret = skip_space(where, fc.last, true);
  Token tok = token_at(caret, fc.last);
  if (tok.kind == Token::End) caret = where;
  const auto length = static_cast<uint32_t>(
      tok.kind == Token::End ? 1 : std::max<ptrdiff_t>(1, tok.end - tok.begin));
  auto error = [&](std::string message) { return SyntaxError{caret, std::move(message), length}; };

  if (tok.kind == Token::Bad) return {caret, unexpected(tok), 1};

  if (which == "no chained relation") return error("relations do not chain; use AND");

  // A reserved word where an expression or name may stand was meant as a
  // name.
  if (which != "'SYSTEM'" && which != "end of header" && which != "end of command") {
    std::string k = keyword_as_name(tok, which == "a system name" ? "a system" : "a variable");
    if (!k.empty()) return error(k);
  }

  if (which == "end of statement" || which == "end of header" || which == "end of END") {
    const char* after = which == "end of statement" ? " after the end of the statement"
                        : which == "end of header"  ? " after the system name"
                                                    : " after 'END'";
    return error(concat(unexpected(tok), after));
  }
  if (which == "end of command") return error("arguments must be separated by blanks");

  if (which == "')'" || which == "']'") {
    const char open = which == "')'" ? '(' : '[';
    std::string m = concat("expected ", which);
    if (const Opener* o = find_opener(fc, open))
      m += concat(" to close '", open, "' ", where_opened(fc, o->at, caret));
    return error(m);
  }
  if (which == "'THEN'" || which == "'ELSE'") {
    const Opener* o = find_opener(fc, 'I');
    const std::string at = o ? concat(" ", where_opened(fc, o->at, caret)) : "";
    if (which == "'THEN'") return error(concat("expected 'THEN' after the condition of 'IF'", at));
    return error(concat("expected 'ELSE' to complete 'IF'", at, " (every IF needs an ELSE)"));
  }

  if (which == "'THEN' of WHEN")
    return error("expected 'THEN' after the condition of 'WHEN' (WHEN condition THEN state = value)");

  if (which == "a value") {
    // "m3:" / "k[pi] :" as the user would write it: the target and its colon.
    It e = where;
    while (e > base && (is_blank(e[-1]) || e[-1] == ':')) --e;
    return error(concat("expected a value after '", prev_token(base, e), ":'"));
  }

  const std::string prev = prev_token(base, where);
  if (prev.empty()) return error(concat("expected ", which));
  return error(concat("expected ", which, " after '", prev, "'"));
}

}  // namespace clyde::detail
