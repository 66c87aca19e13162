// Tools: commands that blocks/ provide (dyngen, blocks/arm/symbolic), found
// by name as blocks are (block_registry.hpp), so that the session need not
// include their headers. A tool reads the text after its name and writes to
// a stream; it changes no session state.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

struct ToolError {
  std::string message;  // a sentence, what was expected
  std::size_t column = 0;  // 0-based offset into the argument text it is about
  std::size_t length = 1;
};

// Runs the tool on `args` (the command line after the tool's name); nullopt
// on success.
using ToolFunction = std::function<std::optional<ToolError>(std::string_view args, std::ostream& out)>;

struct ToolType {
  std::string name = {};   // made lower case when registered
  std::string usage = {};  // "dyngen FILE [ne|le] [...]"
  std::string summary = {};
  ToolFunction run = {};
};

void register_tool(ToolType type);
const ToolType* find_tool(std::string_view lower_name);
std::vector<std::string> tool_names();

}  // namespace clyde::interp
