// What the three grammar translation units share without pulling in Spirit:
// the lexical classes of Clyde's text, the limits that keep the parser's
// stack bounded, and the wording of syntax errors.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.hpp"
#include "lang/source.hpp"

namespace clyde::detail {

using It = const char*;

// Parentheses, IFs and unary operators nested deeper than this are refused
// before they can exhaust the stack.
inline constexpr int kMaxNesting = 200;
// A syntax tree deeper than this (a chain of 5000 '+') is refused: every
// later pass walks the tree recursively.
inline constexpr int kMaxTreeDepth = 4000;

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }
inline bool is_line_end(char c) { return c == '\n' || c == '\r'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
inline bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
// Control bytes other than tab and line ends, DEL, and every non-ASCII byte.
inline bool is_bad_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u >= 0x7f;
}

// Joins message pieces. (g++ 12 at -O3 warns, falsely, on `"text" + string`.)
inline void append_to(std::string& s, std::string_view part) { s.append(part.data(), part.size()); }
inline void append_to(std::string& s, char c) { s += c; }
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::string s;
  (append_to(s, parts), ...);
  return s;
}

// Reserved words, compared case-insensitively.
bool is_keyword(std::string_view word);
// Reserved words that can never begin or continue an expression (all but IF,
// THEN, ELSE, AND, OR, NOT): seeing one where a name belongs means the user
// tried to use it as a name.
bool is_structural_keyword(std::string_view word);
// True when [p, end) starts with `word` (lower case) as a whole word.
bool match_keyword(It p, It end, std::string_view word);

// The word of `words` (lower case) nearest to `typed`, for "did you mean":
// case-insensitive, within an edit distance of a third of the longer word
// (at least 1), and not `typed` itself; empty when none is near. The same
// rule as the interpreter's did_you_mean (interpreter/text/suggest.cpp),
// which lang cannot link.
std::string_view nearest_keyword(std::string_view typed,
                                 std::initializer_list<std::string_view> words);
// A keyword as messages name it: "STATE".
std::string upper(std::string_view word);

// Skips blanks and `"` comments, and line ends too when `newlines`.
It skip_space(It p, It end, bool newlines);

struct Token {
  enum Kind { End, Ident, Number, Punct, Bad };
  Kind kind = End;
  It begin = nullptr;
  It end = nullptr;
  std::string_view text() const { return {begin, static_cast<size_t>(end - begin)}; }
};
// The token that starts at p (p must not be on a blank or comment).
Token token_at(It p, It end);
// A token as messages quote it: long ones cut, bad bytes as \xNN.
std::string show(const Token& t);
std::string show_byte(char c);

// An open construct, remembered while its inside is parsed so that a missing
// closer can name where it was opened.
struct Opener {
  char kind;  // '(' '[' or 'I' for IF
  It at;
};

// A syntax error in its final wording.
struct SyntaxError {
  It at;
  std::string message;
  uint32_t length = 1;
};

SyntaxError too_deep(It at);

// Turns an X3 expectation failure (`which` is the name of the rule that was
// expected, `where` the place) into a sentence. `last` ends the text being
// parsed; `open` lists the constructs open when the failure was thrown.
struct FailureContext {
  const Source& source;
  It last;
  const std::vector<Opener>* open = nullptr;
};
SyntaxError describe_failure(std::string_view which, It where, const FailureContext& fc);

// "unexpected 'x'" for the token at p, or "unexpected character '\x01'".
std::string unexpected(const Token& t);
// The keyword message when t is a structural keyword, else empty.
std::string keyword_as_name(const Token& t, std::string_view what = "a variable");

// X3 recurses through every precedence level for each parenthesis or IF:
// 200 levels take about 1 MB of stack, 6 MB under AddressSanitizer. Text
// that may nest deeper than a few levels is parsed on a thread of its own
// with a large stack, so the caller's stack never decides what parses.
bool may_nest_deeply(It begin, It end);
// Runs f on a thread with a 64 MB stack (inline if no thread can be made);
// rethrows what f throws.
void run_on_large_stack(const std::function<void()>& f);

// Adds `e` to `diags` as an error in `source`.
void report(Diagnostics& diags, const SourcePtr& source, const SyntaxError& e);

}  // namespace clyde::detail
