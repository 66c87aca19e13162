// The command table: every command's name, usage, one-line summary and
// handler in one place, so that `help`, completion and the command reference
// cannot drift apart.
#pragma once

#include <string_view>
#include <vector>

namespace clyde::interp {

class CommandRunner;

struct CommandInfo {
  std::string_view name;
  std::string_view usage;
  std::string_view summary;
  void (CommandRunner::*handler)();  // null: control flow, run by the session
};

const std::vector<CommandInfo>& command_table();
const CommandInfo* find_command(std::string_view lower_name);

}  // namespace clyde::interp
