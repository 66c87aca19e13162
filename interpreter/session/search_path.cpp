#include "interpreter/session/search_path.hpp"

#include "lang/ast.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

std::vector<std::string> candidate_names(const std::string& name) {
  if (fs::path(name).has_extension()) return {name};
  return {name, name + ".t"};
}

std::optional<fs::path> find_directory_named(const std::string& name,
                                             const std::vector<fs::path>& dirs) {
  std::error_code ec;
  if (name.find('/') != std::string::npos) {
    if (fs::is_directory(name, ec)) return fs::path(name);
    return std::nullopt;
  }
  for (const fs::path& dir : dirs)
    for (const std::string& n : candidate_names(name))
      if (fs::is_directory(dir / n, ec)) return dir == "." ? fs::path(n) : dir / n;
  return std::nullopt;
}

std::optional<fs::path> find_on_path(const std::string& name, const std::vector<fs::path>& dirs) {
  std::error_code ec;
  const std::vector<std::string> names = candidate_names(name);
  if (name.find('/') != std::string::npos) {
    for (const std::string& n : names)
      if (fs::is_regular_file(n, ec)) return fs::path(n);
    return std::nullopt;
  }
  for (const fs::path& dir : dirs) {
    // Files of the current directory are named without "./".
    auto in_dir = [&](const fs::path& file) { return dir == "." ? file.filename() : file; };
    for (const std::string& n : names)
      if (fs::is_regular_file(dir / n, ec)) return in_dir(dir / n);
    // Names are case-insensitive: ThreeLinkSys.t answers to threelinksys.
    fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      for (const std::string& n : names)
        if (ast::lower(file) == ast::lower(n) && it->is_regular_file(ec)) return in_dir(it->path());
    }
  }
  return std::nullopt;
}

}  // namespace clyde::interp
