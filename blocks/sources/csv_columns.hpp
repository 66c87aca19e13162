// A CSV file of signals: a header row of names, time first, then one row of
// numbers a sample, time increasing. Read in one place for `import` (every
// column a system output) and `table` (one column as a source).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace clyde::blocks {

struct CsvColumns {
  std::vector<std::string> names;  // the columns after time, each a variable name
  std::vector<double> time;        // strictly increasing, at least one row
  std::vector<std::vector<double>> columns;  // columns[c][row]
};

// Reads `path`; on failure returns nothing and sets `error` to
// "file:line:col: error: ..." sentences (one per line).
std::optional<CsvColumns> read_csv_columns(const std::string& path, std::string& error);

}  // namespace clyde::blocks
