// What the block and tool registries share: a process-wide list of entries
// with a lower-case `name`, where registering a name again replaces the
// entry (so a test may register a variant), kept in registration order.
// Private to the system room (block_registry.cpp, tool_registry.cpp).
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

template <class Entry>
class NamedRegistry {
 public:
  static void add(Entry e) {
    for (char& c : e.name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto& r = entries();
    auto it = std::find_if(r.begin(), r.end(), [&](const Entry& x) { return x.name == e.name; });
    if (it != r.end())
      *it = std::move(e);
    else
      r.push_back(std::move(e));
  }
  static const Entry* find(std::string_view lower_name) {
    for (const Entry& e : entries())
      if (e.name == lower_name) return &e;
    return nullptr;
  }
  static std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const Entry& e : entries()) out.push_back(e.name);
    return out;
  }

 private:
  static std::vector<Entry>& entries() {
    static std::vector<Entry> list;
    return list;
  }
};

}  // namespace clyde::interp
