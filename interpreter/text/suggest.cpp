#include "interpreter/text/suggest.hpp"

#include <algorithm>
#include <cctype>

#include "lang/edit_distance.hpp"

namespace clyde::interp {

std::optional<std::string> nearest_name(std::string_view typed,
                                        const std::vector<std::string>& candidates) {
  if (typed.size() > 64) return std::nullopt;  // nobody mistypes 64 letters
  std::optional<std::string> best;
  size_t best_distance = 0;
  for (const std::string& c : candidates) {
    if (c.size() > 64) continue;
    const size_t d = edit_distance(typed, c);
    const size_t limit = std::max<size_t>(1, std::max(typed.size(), c.size()) / 3);
    if (d == 0 || d > limit) continue;
    if (!best || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view typed, const std::vector<std::string>& candidates) {
  if (auto n = nearest_name(typed, candidates)) return " (did you mean '" + *n + "'?)";
  return "";
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

}  // namespace clyde::interp
