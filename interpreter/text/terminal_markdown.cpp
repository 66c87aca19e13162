#include "interpreter/text/terminal_markdown.hpp"

#include <sstream>
#include <vector>

namespace clyde::interp {
namespace {

// Characters as a terminal counts them: UTF-8 continuation bytes take no column.
size_t columns(std::string_view s) {
  size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// Words of `text` filled into lines of at most `width` columns, the first
// starting with `first`, the others with `rest`.
void fill(std::string& out, const std::string& text, const std::string& first,
          const std::string& rest, size_t width) {
  std::istringstream words(text);
  std::string word, line = first;
  size_t used = columns(first);
  bool empty = true;
  while (words >> word) {
    const size_t w = columns(word);
    if (!empty && used + 1 + w > width) {
      out += line + "\n";
      line = rest;
      used = columns(rest);
      empty = true;
    }
    if (!empty) {
      line += ' ';
      ++used;
    }
    line += word;
    used += w;
    empty = false;
  }
  if (!empty) out += line + "\n";
}

// The list marker of a line ("- ", "* ", "12. "), or 0.
size_t list_marker(std::string_view line) {
  if (starts_with(line, "- ") || starts_with(line, "* ")) return 2;
  size_t i = 0;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
  return i > 0 && starts_with(line.substr(i), ". ") ? i + 2 : 0;
}

}  // namespace

std::string two_columns(const std::vector<std::pair<std::string, std::string>>& rows,
                        size_t indent, size_t term_width, size_t width) {
  std::string out;
  const std::string margin(indent + term_width, ' ');
  for (const auto& [term, description] : rows) {
    std::string first = std::string(indent, ' ') + term;
    if (columns(first) + 2 > margin.size()) {
      out += first + "\n";
      first = margin;
    } else {
      first += std::string(margin.size() - columns(first), ' ');
    }
    fill(out, description, first, margin, width);
  }
  return out;
}

std::string strip_inline_markup(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '`') {  // code: kept as written, markup and all
      const size_t end = text.find('`', i + 1);
      if (end == std::string_view::npos) {
        out += text.substr(i);
        break;
      }
      out += text.substr(i + 1, end - i - 1);
      i = end;
    } else if (c == '[') {  // [words](target) -> words
      const size_t close = text.find("](", i);
      const size_t end = close == std::string_view::npos ? close : text.find(')', close);
      if (end == std::string_view::npos) {
        out += c;
        continue;
      }
      out += strip_inline_markup(text.substr(i + 1, close - i - 1));
      i = end;
    } else if (c == '*' || (c == '_' && (i == 0 || text[i - 1] == ' ' || i + 1 == text.size() ||
                                         text[i + 1] == ' ' || text[i + 1] == '_'))) {
      // emphasis marks; an underscore inside a word (M_1_1) is kept
    } else {
      out += c;
    }
  }
  return out;
}

std::string render_markdown(std::string_view md, size_t width) {
  std::string out, paragraph, first, rest;
  auto flush = [&] {
    if (!paragraph.empty()) fill(out, strip_inline_markup(paragraph), first, rest, width);
    paragraph.clear();
  };
  bool code = false, comment = false;
  size_t start = 0;
  while (start <= md.size()) {
    size_t end = md.find('\n', start);
    if (end == std::string_view::npos) end = md.size();
    const std::string_view line = md.substr(start, end - start);
    start = end + 1;
    if (comment) {
      comment = line.find("-->") == std::string_view::npos;
      continue;
    }
    if (starts_with(line, "```")) {
      flush();
      if (!code) {
        const size_t file = line.find("file=");
        if (file != std::string_view::npos) out += std::string(line.substr(file + 5)) + ":\n";
      }
      code = !code;
      continue;
    }
    if (code) {
      out += line.empty() ? "\n" : "    " + std::string(line) + "\n";
      continue;
    }
    if (starts_with(line, "<!--")) {
      flush();
      comment = line.find("-->") == std::string_view::npos;
      continue;
    }
    if (line.empty()) {
      flush();
      if (!out.empty() && !starts_with(out.substr(out.size() - std::min<size_t>(2, out.size())), "\n\n"))
        out += "\n";
      continue;
    }
    if (starts_with(line, "#")) {
      flush();
      size_t level = 0;
      while (level < line.size() && line[level] == '#') ++level;
      const std::string title = strip_inline_markup(line.substr(std::min(line.size(), level + 1)));
      out += title + "\n" + std::string(columns(title), level <= 1 ? '=' : '-') + "\n";
      continue;
    }
    if (const size_t marker = list_marker(line)) {
      flush();
      first = "  " + std::string(line.substr(0, marker));
      rest = std::string(first.size(), ' ');
      paragraph = std::string(line.substr(marker));
      continue;
    }
    if (starts_with(line, "|")) {  // a table row, as written without markup
      flush();
      if (line.find("---") == std::string_view::npos) out += strip_inline_markup(line) + "\n";
      continue;
    }
    if (paragraph.empty()) first = rest = "";
    paragraph += (paragraph.empty() ? "" : " ") + std::string(line);
  }
  flush();
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

}  // namespace clyde::interp
