#include "interpreter/text/number_format.hpp"

#include <charconv>
#include <cmath>

namespace clyde::interp {
namespace {

// to_chars writes the sign of a NaN ("-nan" for sqrt(-1) on x86); a reader
// of a message or a file gains nothing from it.
bool non_finite(double x, std::string& text) {
  if (std::isnan(x)) text = "nan";
  else if (std::isinf(x)) text = x > 0 ? "inf" : "-inf";
  else return false;
  return true;
}

}  // namespace

std::string format_number(double x) {
  std::string text;
  if (non_finite(x, text)) return text;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string format_number(double x, int significant_digits) {
  std::string text;
  if (non_finite(x, text)) return text;
  // More than 17 digits tell nothing more about a double.
  const int digits = significant_digits < 1 ? 1 : significant_digits > 17 ? 17 : significant_digits;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

std::string format_full(double x) { return format_number(x, 17); }

std::string count_text(long long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace clyde::interp
