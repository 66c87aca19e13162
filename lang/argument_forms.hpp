// The forms a command argument takes once its text is known: a variable
// reference, a plot item, a block spec and a `$` template. They are parsed
// when the command runs, after a macro argument has been replaced by the
// text it was given, so they are entry points of their own rather than part
// of parse_command_file. Each parses the whole of [begin, end) of `source`
// (no blanks are skipped), reports a malformed text to `diags` and then
// returns nothing; offsets in the results are offsets in `source`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde {

namespace ast {

// A piece of text as it stands for something (a block argument, a file, a
// template's literal), and the bytes of the source it came from.
struct Text {
  std::string text;
  uint32_t offset = 0;
  uint32_t end = 0;
};

// `y` against time, or `y(x)` for a phase plot; both may name a system,
// `theta1[arm](t)`.
struct PlotItem {
  Ref y;
  std::optional<Ref> x;
};

// `[NAME=]TYPE[(ARG,...)]`, a native block of TYPE named NAME (default:
// TYPE), or `[NAME=]FILE.csv`, measured data named NAME (default: the
// file's stem). Which one is decided by the text: a spec that ends in
// `.csv` (any case) after its NAME= and something before is a file.
struct BlockSpec {
  enum class Kind { Block, File };
  Kind kind = Kind::Block;
  std::optional<Name> alias;
  Name type;               // Block only, as written
  Text file;               // File only, as written (not searched for)
  std::vector<Text> args;  // Block only; `arm(a,,b)` has two (empty ones dropped)
  bool parenthesised = false;  // Block only: `arm()` and `arm(x)`, not `arm`
  // A bare name (`arm`, `ThreeLinkSys`): a block or a system file's name.
  bool bare() const { return kind == Kind::Block && !alias && !parenthesised; }
};

// A word or quoted string with `$name`, `${name}` (a macro argument's text or
// a LET variable's value) and `$$` (a dollar sign): `out/run$i.csv` is the
// text "out/run", the name i and the text ".csv". Adjacent text is one
// piece; `$$` counts as text "$".
struct TemplatePiece {
  enum class Kind { Text, Name };
  Kind kind = Kind::Text;
  std::string text;  // Text: the literal text
  Name name;         // Name: what follows $ or stands in ${...}
  uint32_t offset = 0;  // the piece in the source, `$`, `${` and `}` included
  uint32_t end = 0;
};

struct WordTemplate {
  std::vector<TemplatePiece> pieces;
  // False for text without `$` (a single Text piece, or none when empty).
  bool has_names() const;
};

}  // namespace ast

// `x` or `x[sys]`.
std::optional<ast::Ref> parse_reference(const SourcePtr& source, uint32_t begin, uint32_t end,
                                        Diagnostics& diags);

// `y`, `y(x)`, each a reference.
std::optional<ast::PlotItem> parse_plot_item(const SourcePtr& source, uint32_t begin,
                                             uint32_t end, Diagnostics& diags);

// `[NAME=]TYPE[(ARG,...)]` or `[NAME=]FILE.csv`. An argument is any text
// without `,`, `(` and `)`, blanks included.
std::optional<ast::BlockSpec> parse_block_spec(const SourcePtr& source, uint32_t begin,
                                               uint32_t end, Diagnostics& diags);

// Text with `$name`, `${name}` and `$$`. A name after `$` is letters, digits
// and _ (as many as follow); inside braces it is everything up to the `}`.
std::optional<ast::WordTemplate> parse_word_template(const SourcePtr& source, uint32_t begin,
                                                     uint32_t end, Diagnostics& diags);

}  // namespace clyde
