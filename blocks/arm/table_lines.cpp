// The arm tables' shared line format (table_lines.hpp).
#include "blocks/arm/table_lines.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace clyde::blocks::arm::table {

std::vector<Token> split_columns(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) tokens.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return tokens;
}

bool products_follow(const std::vector<Token>& t) {
  return kAfterLink < t.size() && t[kAfterLink].text.find('=') == std::string_view::npos;
}

std::optional<std::string> read_table_file(const std::string& path,
                                           std::vector<std::string>& errors) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back(path + ": error: cannot open the file (" + std::strerror(errno) + ")");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void LineReader::read_lines(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_;
    const std::size_t comment = line.find('"');
    if (comment != std::string_view::npos) line = line.substr(0, comment);
    // Trailing blanks before the end or the comment do not move the column.
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    end_col_ = static_cast<int>(line.size()) + 1;
    const std::vector<Token> t = split_columns(line);
    if (!t.empty()) read_line(t);
    start = end + 1;
  }
}

void LineReader::require_joints(std::size_t joints) {
  if (joints == 0 && errors_.empty())
    error_at(1, 1, "the table has no joint lines (a joint line starts with R or P)");
}

void LineReader::error_at(int line, int col, const std::string& message) {
  errors_.push_back(std::string(file_) + ":" + std::to_string(line) + ":" + std::to_string(col) +
                    ": error: " + message);
}

bool LineReader::once(const Token& head) {
  const auto [it, first] = seen_.try_emplace(std::string(head.text), line_);
  if (!first)
    error(head.col, std::string(head.text) + " is given twice (first on line " +
                        std::to_string(it->second) + ")");
  return first;
}

std::optional<std::size_t> LineReader::joint_setting(const Token& column) {
  const std::size_t eq = column.text.find('=');
  if (eq == std::string_view::npos) {
    error(column.col, "expected a setting friction=, spring=, rest= or damper=, found '" +
                          std::string(column.text) + "'");
    return std::nullopt;
  }
  const std::string_view key = column.text.substr(0, eq);
  for (std::size_t s = 0; s < kJointSettings.size(); ++s)
    if (key == kJointSettings[s]) return s;
  error(column.col, "unknown setting '" + std::string(key) +
                        "'; a joint line takes friction=, spring=, rest= and damper=");
  return std::nullopt;
}

}  // namespace clyde::blocks::arm::table
