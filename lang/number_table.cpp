#include "lang/number_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>

namespace clyde {
namespace {

bool is_name(std::string_view s) {
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (s.empty() || !letter(s[0])) return false;
  for (char c : s)
    if (!letter(c) && !std::isdigit(static_cast<unsigned char>(c)) && c != '[' && c != ']') return false;
  return true;
}

struct Cell {
  std::string_view text;
  uint32_t offset;
};

// The cells of one line [begin, end), blanks around each trimmed.
std::vector<Cell> cells(std::string_view text, uint32_t begin, uint32_t end) {
  std::vector<Cell> out;
  uint32_t start = begin;
  for (uint32_t i = begin; i <= end; ++i)
    if (i == end || text[i] == ',') {
      uint32_t a = start, b = i;
      while (a < b && (text[a] == ' ' || text[a] == '\t')) ++a;
      while (b > a && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
      out.push_back({text.substr(a, b - a), a});
      start = i + 1;
    }
  return out;
}

}  // namespace

std::optional<NumberTable> parse_number_table(const SourcePtr& source, Diagnostics& diags) {
  const std::string_view text = source->text();
  NumberTable t;
  t.source = source;
  const size_t errors_before = diags.size();
  bool header = true;
  for (uint32_t begin = 0; begin < text.size();) {
    uint32_t end = begin;
    while (end < text.size() && text[end] != '\n') ++end;
    const uint32_t next = end + 1;
    if (end > begin && text[end - 1] == '\r') --end;
    if (end == begin) {
      begin = next;
      continue;
    }
    const std::vector<Cell> row = cells(text, begin, end);
    if (header) {
      header = false;
      for (const Cell& c : row) {
        if (!is_name(c.text)) {
          diags.error(source, c.offset, "expected a column name (a parameter or state), found '" +
                                            std::string(c.text) + "'",
                      static_cast<uint32_t>(std::max<size_t>(1, c.text.size())));
          continue;
        }
        t.names.emplace_back(c.text);
        t.name_offsets.push_back(c.offset);
      }
    } else if (row.size() != t.names.size()) {
      diags.error(source, begin, "expected " + std::to_string(t.names.size()) +
                                     " numbers, as the header has names, found " +
                                     std::to_string(row.size()));
    } else {
      std::vector<double> values;
      for (const Cell& c : row) {
        double v = 0;
        const char* b = c.text.data();
        const auto r = std::from_chars(b, b + c.text.size(), v);
        if (c.text.empty() || r.ec != std::errc() || r.ptr != b + c.text.size()) {
          diags.error(source, c.offset, "expected a number, found '" + std::string(c.text) + "'",
                      static_cast<uint32_t>(std::max<size_t>(1, c.text.size())));
          break;
        }
        values.push_back(v);
      }
      if (values.size() == row.size()) t.rows.push_back(std::move(values));
    }
    if (diags.size() - errors_before >= 10) break;
    begin = next;
  }
  if (diags.size() == errors_before && t.rows.empty())
    diags.error(source, 0, header ? "the file is empty: expected a header row of names, then rows of numbers"
                                  : "no rows of numbers under the header");
  if (diags.size() != errors_before) return std::nullopt;
  return t;
}

}  // namespace clyde
