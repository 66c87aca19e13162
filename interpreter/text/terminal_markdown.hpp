// Markdown as a terminal shows it: what `help` prints from docs/commands.md.
// Headings are underlined, paragraphs and list items re-wrapped without
// their markup (`code`, *emphasis*, [links](target) become plain words),
// code blocks indented by four without their fences (a ```clyde file=NAME
// block is headed "NAME:"), HTML comments dropped.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace clyde::interp {

std::string render_markdown(std::string_view markdown, size_t width = 78);

// Rows of a term and its description in two columns: each description starts
// at column `indent + term_width` and wraps there; a term too long for its
// column has its description on the next line.
std::string two_columns(const std::vector<std::pair<std::string, std::string>>& rows,
                        size_t indent = 2, size_t term_width = 26, size_t width = 80);

// `text` without inline markup: "`simu T0 T1`" -> "simu T0 T1",
// "[blocks.md](blocks.md)" -> "blocks.md", "*a*" / "**a**" -> "a".
std::string strip_inline_markup(std::string_view text);

}  // namespace clyde::interp
