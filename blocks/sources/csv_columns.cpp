#include "blocks/sources/csv_columns.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <string_view>
#include <utility>

namespace clyde::blocks {
namespace {

// A column name must be a variable name of the system language: a letter or
// _, then letters, digits and _ (lang/'s rule, which blocks may not include).
bool is_identifier(std::string_view s) {
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (s.empty() || !letter(s[0])) return false;
  for (char c : s)
    if (!(letter(c) || std::isdigit(static_cast<unsigned char>(c)))) return false;
  return true;
}

}  // namespace

std::optional<CsvColumns> read_csv_columns(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": error: cannot open the file";
    return std::nullopt;
  }
  auto at = [&](int line, size_t col, const std::string& msg) {
    if (!error.empty()) error += "\n";
    error += path + ":" + std::to_string(line) + ":" + std::to_string(col + 1) + ": error: " + msg;
  };
  std::string line;
  std::vector<std::string> names;
  std::vector<double> time;
  std::vector<std::vector<double>> columns;
  int line_no = 0;
  bool header_seen = false;  // the first line names the columns, time first
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::pair<std::string, size_t>> cells;  // text and column
    size_t start = 0;
    for (size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') {
        std::string cell = line.substr(start, i - start);
        size_t lead = 0;
        while (lead < cell.size() && cell[lead] == ' ') ++lead;
        while (!cell.empty() && cell.back() == ' ') cell.pop_back();
        cells.emplace_back(cell.substr(std::min(lead, cell.size())), start + lead);
        start = i + 1;
      }
    if (!header_seen) {
      header_seen = true;
      // The header: time's column, then one name per output.
      if (cells.size() < 2) {
        at(line_no, 0, "expected a header row: time, then at least one column name");
        return std::nullopt;
      }
      for (size_t c = 1; c < cells.size(); ++c) {
        if (!is_identifier(cells[c].first)) {
          at(line_no, cells[c].second, "'" + cells[c].first + "' cannot name a variable (letters, digits and _)");
          continue;
        }
        for (const std::string& n : names)
          if (n == cells[c].first) at(line_no, cells[c].second, "a second column named '" + n + "'");
        names.push_back(cells[c].first);
      }
      if (!error.empty()) return std::nullopt;
      columns.resize(names.size());
      continue;
    }
    if (cells.size() != names.size() + 1) {
      at(line_no, 0, "expected " + std::to_string(names.size() + 1) + " numbers, found " +
                         std::to_string(cells.size()));
      if (error.size() > 4000) break;
      continue;
    }
    std::vector<double> row;
    for (const auto& [text, col] : cells) {
      double v = 0;
      const char* b = text.data();
      auto r = std::from_chars(b, b + text.size(), v);
      if (text.empty() || r.ec != std::errc() || r.ptr != b + text.size()) {
        at(line_no, col, "expected a number, found '" + text + "'");
        break;
      }
      row.push_back(v);
    }
    if (row.size() != cells.size()) continue;
    if (!time.empty() && !(row[0] > time.back())) {
      at(line_no, cells[0].second, "time must increase from row to row");
      continue;
    }
    time.push_back(row[0]);
    for (size_t c = 0; c < names.size(); ++c) columns[c].push_back(row[c + 1]);
  }
  if (!error.empty()) return std::nullopt;
  if (time.empty()) {
    error = path + ": error: the file holds no data rows";
    return std::nullopt;
  }
  return CsvColumns{std::move(names), std::move(time), std::move(columns)};
}

}  // namespace clyde::blocks
