// A CSV file of numbers under named columns: a header row of names, then one
// row of numbers a line (blank lines skipped), every cell placed in the
// source so that errors read file:line:col. What `sweep file` reads its
// list of points from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lang/diagnostics.hpp"

namespace clyde {

struct NumberTable {
  SourcePtr source;
  std::vector<std::string> names;     // as written
  std::vector<uint32_t> name_offsets; // where each is in source
  std::vector<std::vector<double>> rows;  // rows[r][column]
};

// Nothing (and errors in `diags`) for a header that is not names, a row of
// the wrong width or a cell that is not a number, or no rows at all.
std::optional<NumberTable> parse_number_table(const SourcePtr& source, Diagnostics& diags);

}  // namespace clyde
