// "Did you mean ...?": the nearest of a set of names to a mistyped one.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

// Case-insensitive; a candidate counts as near when its edit distance is at
// most a third of the longer name's length (at least 1).
std::optional<std::string> nearest_name(std::string_view typed,
                                        const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view typed, const std::vector<std::string>& candidates);

// "a, b, c" for messages.
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");

}  // namespace clyde::interp
