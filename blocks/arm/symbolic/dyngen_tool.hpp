// The dyngen tool (`dyngen FILE [ne|le] [text|latex|system FILE.t]`), for
// the interpreter's tool registry; no GiNaC in this header.
#pragma once

#include "interpreter/system/tool_registry.hpp"

namespace clyde::blocks::arm::symbolic {

interp::ToolType dyngen_tool();

}  // namespace clyde::blocks::arm::symbolic
