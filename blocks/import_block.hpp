// Measured data as a system: a CSV file (a header row of names, time first)
// becomes a block whose outputs are its columns, interpolated linearly in
// time, so data can be plotted against and connected to models.
#pragma once

#include <memory>
#include <string>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

// Reads `path`; on failure returns null and sets `error` to
// "file:line:col: error: ..." sentences (one per line).
std::unique_ptr<interp::Block> import_csv(const std::string& path, std::string& error);

}  // namespace clyde::blocks
