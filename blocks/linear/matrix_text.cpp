#include "blocks/linear/matrix_text.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace clyde::blocks {

std::optional<std::vector<double>> parse_numbers(const std::string& text, std::string& error) {
  std::istringstream words(text);
  std::vector<double> out;
  std::string w;
  while (words >> w) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(w.c_str(), &end);
    if (*end || errno == ERANGE || !std::isfinite(v)) {
      error = "expected a number, not '" + w + "'";
      return std::nullopt;
    }
    out.push_back(v);
  }
  if (out.empty()) {
    error = "expected numbers separated by blanks";
    return std::nullopt;
  }
  return out;
}

std::optional<Eigen::MatrixXd> parse_matrix(const std::string& text, std::string& error) {
  std::vector<std::vector<double>> rows;
  std::string row;
  std::istringstream in(text);
  while (std::getline(in, row, ';')) {
    auto numbers = parse_numbers(row, error);
    if (!numbers) {
      if (row.find_first_not_of(" \t\r\n") == std::string::npos)
        error = "an empty row in '" + text + "'";
      return std::nullopt;
    }
    if (!rows.empty() && numbers->size() != rows.front().size()) {
      error = "row " + std::to_string(rows.size() + 1) + " of '" + text + "' has " +
              std::to_string(numbers->size()) + " numbers, row 1 has " +
              std::to_string(rows.front().size());
      return std::nullopt;
    }
    rows.push_back(std::move(*numbers));
  }
  if (rows.empty()) {
    error = "expected a matrix: rows of numbers separated by ';'";
    return std::nullopt;
  }
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return M;
}

std::optional<std::vector<std::optional<Eigen::MatrixXd>>> read_matrix_file(
    const std::string& path, const std::vector<std::string>& names, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read the matrix file '" + path + "'";
    return std::nullopt;
  }
  std::vector<std::optional<Eigen::MatrixXd>> out(names.size());
  std::vector<std::string> text(names.size());
  std::vector<int> first_line(names.size(), 0);
  int current = -1, line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    const size_t comment = line.find_first_of("\"#");
    if (comment != std::string::npos) line.erase(comment);
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos) continue;
    if (std::isalpha(static_cast<unsigned char>(line[start]))) {
      size_t end = start;
      while (end < line.size() && std::isalnum(static_cast<unsigned char>(line[end]))) ++end;
      const std::string name = line.substr(start, end - start);
      current = -1;
      for (size_t k = 0; k < names.size(); ++k)
        if (names[k] == name || (name.size() == 1 && std::toupper(name[0]) == names[k][0] && names[k].size() == 1))
          current = static_cast<int>(k);
      if (current < 0) {
        std::string known;
        for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
        error = path + ":" + std::to_string(line_no) + ": expected a matrix name (" + known +
                "), not '" + name + "'";
        return std::nullopt;
      }
      if (first_line[static_cast<size_t>(current)] != 0) {
        error = path + ":" + std::to_string(line_no) + ": " + name + " is given twice (first on line " +
                std::to_string(first_line[static_cast<size_t>(current)]) + ")";
        return std::nullopt;
      }
      first_line[static_cast<size_t>(current)] = line_no;
      line = line.substr(end);
      const size_t sep = line.find_first_not_of(" \t");
      if (sep != std::string::npos && (line[sep] == ':' || line[sep] == '=')) line.erase(0, sep + 1);
    } else if (current < 0) {
      error = path + ":" + std::to_string(line_no) + ": numbers before any matrix name (A, B, C or D)";
      return std::nullopt;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string& t = text[static_cast<size_t>(current)];
    t += (t.empty() ? "" : ";") + line;
  }
  for (size_t k = 0; k < names.size(); ++k) {
    if (first_line[k] == 0) continue;
    std::string why;
    out[k] = parse_matrix(text[k], why);
    if (!out[k]) {
      error = path + ":" + std::to_string(first_line[k]) + ": " + names[k] + ": " + why;
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace clyde::blocks
