// Finding files by name on the session's search path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clyde::interp {

// Where a name is found in `dirs` (in order: the current directory, the
// directory of the running macro, then each directory of CLYDE_PATH). Tries
// NAME, NAME.t, and a case-insensitive match of either (names are
// case-insensitive).
std::optional<std::filesystem::path> find_on_path(const std::string& name,
                                                  const std::vector<std::filesystem::path>& dirs);

}  // namespace clyde::interp
