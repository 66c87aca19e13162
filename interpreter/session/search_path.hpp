// Finding files by name on the session's search path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clyde::interp {

// The names a file NAME may have: NAME, and NAME.t when NAME has no extension.
std::vector<std::string> candidate_names(const std::string& name);

// Where a name is found in `dirs` (in order: the current directory, the
// directory of the running macro, then each directory of CLYDE_PATH). Tries
// each candidate name, then a case-insensitive match of one (names are
// case-insensitive). Directories are not found.
std::optional<std::filesystem::path> find_on_path(const std::string& name,
                                                  const std::vector<std::filesystem::path>& dirs);

// A directory where find_on_path looks for a file of that name, for saying
// "is a directory" rather than "not found".
std::optional<std::filesystem::path> find_directory_named(const std::string& name,
                                                          const std::vector<std::filesystem::path>& dirs);

}  // namespace clyde::interp
