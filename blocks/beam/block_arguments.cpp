#include "blocks/beam/block_arguments.hpp"

#include <cstdlib>

#include "interpreter/system/parameter_range.hpp"

namespace clyde::blocks::beam {

bool read_count(const std::string& text, std::string_view name, const interp::Range& range,
                std::string_view expected, int& value, std::string& error) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end) {
    error = "expected " + std::string(expected) + ", not '" + text + "'";
    return false;
  }
  if (auto problem = interp::check_range(name, range, v)) {
    error = *problem;
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

}  // namespace clyde::blocks::beam
