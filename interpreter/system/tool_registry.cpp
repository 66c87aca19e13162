#include "interpreter/system/tool_registry.hpp"

#include "interpreter/system/named_registry.hpp"

namespace clyde::interp {

void register_tool(ToolType type) { NamedRegistry<ToolType>::add(std::move(type)); }

const ToolType* find_tool(std::string_view lower_name) { return NamedRegistry<ToolType>::find(lower_name); }

std::vector<std::string> tool_names() { return NamedRegistry<ToolType>::names(); }

}  // namespace clyde::interp
