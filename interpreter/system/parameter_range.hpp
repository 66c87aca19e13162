// Parameter ranges checked in one place with one message form,
// "n must be an integer >= 1 and <= 4096, not 0.5": at the start of every
// run (Block::start), where a value is typed (`par`), and by a factory for
// the numbers among its `syst` arguments.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "interpreter/system/block.hpp"

namespace clyde::interp {

// The range in words: ">= 0", "an integer >= 1 and <= 4096", "> 0 and < 1";
// "" when any value will do.
std::string range_text(const Range& range);

// Why `value` is outside `range`, as "NAME must be RANGE, not VALUE", or
// nothing when it is inside.
std::optional<std::string> check_range(std::string_view name, const Range& range, double value);

// Why parameter `var` of `block` cannot be `value`, or nothing when it can
// (a variable that is no parameter takes any value). `var` indexes
// block.variables(), as it does the CheckedSystem that block_system() makes
// of the block. The caller names the system, as the simulator does:
// "beam: E must be > 0, not -1".
std::optional<std::string> check_parameter(const Block& block, int var, double value);

}  // namespace clyde::interp
