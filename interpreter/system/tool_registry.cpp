#include "interpreter/system/tool_registry.hpp"

#include <algorithm>

namespace clyde::interp {
namespace {

std::vector<ToolType>& registry() {
  static std::vector<ToolType> tools;
  return tools;
}

}  // namespace

void register_tool(ToolType type) {
  auto& r = registry();
  auto it = std::find_if(r.begin(), r.end(), [&](const ToolType& t) { return t.name == type.name; });
  if (it != r.end())
    *it = std::move(type);
  else
    r.push_back(std::move(type));
}

const ToolType* find_tool(std::string_view lower_name) {
  for (const ToolType& t : registry())
    if (t.name == lower_name) return &t;
  return nullptr;
}

std::vector<std::string> tool_names() {
  std::vector<std::string> out;
  for (const ToolType& t : registry()) out.push_back(t.name);
  return out;
}

}  // namespace clyde::interp
