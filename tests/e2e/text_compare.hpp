// Comparison of program output with expected text: line by line, numbers
// within a tolerance (1e-6 relative, 1e-9 absolute), everything else exact;
// an expected line ending in "..." needs only to match the start.
#pragma once

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace clyde::test {

inline std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// Tokens: runs of number characters, and single other characters.
inline std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    const char* begin = line.c_str() + i;
    char* end = nullptr;
    const bool starts_number = std::isdigit(static_cast<unsigned char>(line[i])) ||
                               ((line[i] == '-' || line[i] == '.') && i + 1 < line.size() &&
                                (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '.'));
    if (starts_number) {
      std::strtod(begin, &end);
      if (end > begin) {
        out.emplace_back(begin, static_cast<const char*>(end));
        i += static_cast<size_t>(end - begin);
        continue;
      }
    }
    out.emplace_back(1, line[i]);
    ++i;
  }
  return out;
}

inline bool same_token(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* ea = nullptr;
  char* eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea);
  const double y = std::strtod(b.c_str(), &eb);
  if (*ea || *eb || a.empty() || b.empty()) return false;
  if (!std::isdigit(static_cast<unsigned char>(a.back())) || !std::isdigit(static_cast<unsigned char>(b.back())))
    return false;
  return std::fabs(x - y) <= 1e-9 + 1e-6 * std::max(std::fabs(x), std::fabs(y));
}

inline bool compare(const std::string& what, const std::string& expected, const std::string& actual) {
  const auto e = split_lines(expected), a = split_lines(actual);
  bool ok = e.size() == a.size();
  for (size_t i = 0; ok && i < e.size(); ++i) {
    // An expected line ending in "..." matches any line that starts so (for
    // figures that change from run to run, such as wall times).
    const bool prefix = e[i].size() >= 3 && e[i].compare(e[i].size() - 3, 3, "...") == 0;
    const auto te = tokens(prefix ? e[i].substr(0, e[i].size() - 3) : e[i]);
    auto ta = tokens(a[i]);
    if (prefix && ta.size() > te.size()) ta.resize(te.size());
    ok = te.size() == ta.size();
    for (size_t k = 0; ok && k < te.size(); ++k) ok = same_token(te[k], ta[k]);
    if (!ok) {
      std::cerr << what << ": line " << i + 1 << " differs\n  expected: " << e[i]
                << "\n  actual:   " << a[i] << '\n';
      return false;
    }
  }
  if (!ok) {
    std::cerr << what << ": expected " << e.size() << " lines, got " << a.size() << "\n--- expected\n"
              << expected << "--- actual\n" << actual;
  }
  return ok;
}

}  // namespace clyde::test
