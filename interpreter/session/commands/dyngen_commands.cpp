// dyngen: symbolic arm dynamics, a tool of blocks/arm/symbolic found by name
// in interpreter/system's tool registry (the session includes no block).
#include <sstream>

#include "interpreter/session/command_runner.hpp"
#include "interpreter/system/tool_registry.hpp"

namespace clyde::interp {

void CommandRunner::dyngen() {
  const ToolType* tool = find_tool("dyngen");
  if (!tool) fail(cmd_.offset, "dyngen is not available in this build", cmd_.verb.length());
  const std::string& text = src_->text();
  const uint32_t begin = std::min<uint32_t>(cmd_.rest_offset, static_cast<uint32_t>(text.size()));
  const uint32_t end = std::max(begin, std::min<uint32_t>(cmd_.end, static_cast<uint32_t>(text.size())));
  std::ostringstream out;
  if (const auto err = tool->run(std::string_view(text).substr(begin, end - begin), out))
    fail(static_cast<uint32_t>(begin + err->column), err->message,
         static_cast<uint32_t>(std::max<std::size_t>(1, err->length)));
  s_.out() << out.str();
}

}  // namespace clyde::interp
