// The `syst` arguments the beam blocks share: a count (the order or the
// number of parts) read and range-checked with the project's one message
// form ("n must be an integer >= 2 and <= 12, not 1").
#pragma once

#include <string>
#include <string_view>

#include "interpreter/system/block_variable.hpp"

namespace clyde::blocks::beam {

// Reads `text` as `name`, a number within `range`, into `value`; false with
// `error` set when it is out of range, or no number ("expected EXPECTED,
// not 'TEXT'", EXPECTED saying what the block takes there).
bool read_count(const std::string& text, std::string_view name, const interp::Range& range,
                std::string_view expected, int& value, std::string& error);

}  // namespace clyde::blocks::beam
