// The one way numbers become text, for messages, listings and files: '.'
// decimals whatever the locale, and "nan", "inf", "-inf" for the non-finite
// (a NaN's sign is not shown).
#pragma once

#include <string>

namespace clyde::interp {

// Values and times in messages: ten significant digits, enough to tell them apart.
inline constexpr int kMessageDigits = 10;

// The shortest text that reads back to the same double ("0.1", "1e-08").
std::string format_number(double x);

// At most `significant_digits` significant digits, as printf's %.Ng
// ("3.141592654" for pi and 10), 1 to 17: for times and values in
// messages, where the last digits would be noise.
std::string format_number(double x, int significant_digits);

// All 17 significant digits ("0.10000000000000001"), for files that other
// programs read back (CSV, SIMNON data).
std::string format_full(double x);

// A count and its noun, plural unless 1: "1 iteration", "3 iterations".
std::string count_text(long long n, const std::string& noun);

}  // namespace clyde::interp
