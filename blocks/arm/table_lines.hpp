// The line format both arm tables share (dh_table.hpp): lines, comments,
// columns with their positions, located errors, settings given once and the
// joint line's layout. The numeric reader (dh_table.cpp) and the symbolic one
// (symbolic/symbolic_table.cpp) derive from LineReader and read the columns
// as their own values.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::blocks::arm::table {

// One whitespace-separated column of a line; col is 1-based (bytes, a tab
// counts one).
struct Token {
  std::string_view text;
  int col;
};

// A joint line: R or P, these eleven columns, optionally the three
// off-diagonal inertias, then name=value settings.
inline constexpr std::array<const char*, 11> kLinkColumns = {
    "a", "alpha", "d", "theta", "mass", "cx", "cy", "cz", "Ixx", "Iyy", "Izz"};
inline constexpr std::array<const char*, 3> kProductColumns = {"Ixy", "Ixz", "Iyz"};
inline constexpr std::array<const char*, 4> kJointSettings = {"friction", "spring", "rest",
                                                              "damper"};
// The column of the first off-diagonal inertia, or of the first setting.
inline constexpr std::size_t kAfterLink = kLinkColumns.size() + 1;

// The whitespace-separated columns of a line (comments are the caller's).
std::vector<Token> split_columns(std::string_view line);

// Whether the columns after a link's eleven are the three products (the
// first has no '=') rather than settings.
bool products_follow(const std::vector<Token>& t);

// The text of the file, or nullopt with "path: error: cannot open the file
// (reason)" added to errors.
std::optional<std::string> read_table_file(const std::string& path,
                                           std::vector<std::string>& errors);

// A table read from its file with parse(text, path), or Table{} holding the
// error that it cannot be opened.
template <class Table, class Parse>
Table read_table(const std::string& path, Parse parse) {
  Table out;
  const std::optional<std::string> text = read_table_file(path, out.errors);
  return text ? parse(*text, path) : out;
}

class LineReader {
 public:
  explicit LineReader(std::string_view file) : file_(file) {}
  virtual ~LineReader() = default;

 protected:
  // Calls read_line for each line that has columns (a " starts a comment that
  // runs to the end of the line; \n or \r\n ends a line).
  void read_lines(std::string_view text);
  virtual void read_line(const std::vector<Token>& t) = 0;
  // After the reading: a table of no joint lines (and no other error) is one.
  void require_joints(std::size_t joints);

  // "file:line:col: error: message", at the line being read or at `line`.
  void error(int col, const std::string& message) { error_at(line_, col, message); }
  void error_at(int line, int col, const std::string& message);

  // The first time the line's head (gravity, end_mass, ...) is given; an
  // error "X is given twice (first on line N)" otherwise.
  bool once(const Token& head);

  // Which of kJointSettings the column key=value sets, or an error.
  std::optional<std::size_t> joint_setting(const Token& column);

  int line() const { return line_; }
  // Just past the line's last column: where a missing column is reported.
  int end_col() const { return end_col_; }
  std::vector<std::string>& errors() { return errors_; }

 private:
  std::string_view file_;
  std::vector<std::string> errors_;
  int line_ = 0;
  int end_col_ = 1;
  std::map<std::string, int, std::less<>> seen_;  // the line of each head given
};

}  // namespace clyde::blocks::arm::table
