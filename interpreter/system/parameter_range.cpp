#include "interpreter/system/parameter_range.hpp"

#include <cmath>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

std::string range_text(const Range& r) {
  std::string bounds;
  auto bound = [&](const std::optional<double>& b, const char* op) {
    if (!b) return;
    bounds += (bounds.empty() ? "" : " and ") + std::string(op) + " " + format_number(*b, 10);
  };
  bound(r.min, ">=");
  bound(r.above, ">");
  bound(r.max, "<=");
  bound(r.below, "<");
  if (!r.integer) return bounds;
  return bounds.empty() ? "an integer" : "an integer " + bounds;
}

std::optional<std::string> check_range(std::string_view name, const Range& r, double v) {
  // Written so that NaN fails every bound.
  const bool inside = (!r.min || v >= *r.min) && (!r.above || v > *r.above) &&
                      (!r.max || v <= *r.max) && (!r.below || v < *r.below) &&
                      (!r.integer || std::floor(v) == v);
  if (inside) return std::nullopt;
  return std::string(name) + " must be " + range_text(r) + ", not " + format_number(v, 10);
}

std::optional<std::string> check_parameter(const Block& block, int var, double value) {
  if (var < 0 || static_cast<size_t>(var) >= block.variables().size()) return std::nullopt;
  const BlockVariable& v = block.variables()[static_cast<size_t>(var)];
  if (v.kind != BlockVarKind::Parameter) return std::nullopt;
  return check_range(v.name, v.range, value);
}

}  // namespace clyde::interp
