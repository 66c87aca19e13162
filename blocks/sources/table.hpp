// `table(FILE[,COLUMN][,zoh|linear])`: one column of a CSV file (read as
// `import` reads it: csv_columns.hpp) as a source,
//   y(t) = gain f(t - delay) + offset,
// f the column held from each row to the next (zoh, the default) or
// interpolated linearly between rows (linear), its end values before the
// first row and after the last. COLUMN may be left out when the file has one
// column after time. Both holds are sampled at every row's time (+ delay):
// with zoh, y is a discrete output set there; with linear, y is computed
// from time and the samples only make the breakpoints points that the
// solver stops at, so it never steps across a kink.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

std::unique_ptr<interp::Block> make_table(const std::vector<std::string>& args, std::string& error);
interp::BlockType table_type();

}  // namespace clyde::blocks::sources
