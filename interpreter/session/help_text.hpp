// The command reference, docs/commands.md, compiled into Clyde so that
// `help COMMAND` prints the same text the documentation shows.
#pragma once

#include <string>
#include <string_view>

namespace clyde::interp {

// docs/commands.md as it was when Clyde was built.
std::string_view commands_markdown();

// The section of docs/commands.md about `command` (lower case), as
// Markdown: its heading and text up to the next section, or "" when it has none.
std::string help_section(std::string_view command);

// What `help COMMAND` prints: the section rendered for a terminal, followed
// by the system files its examples load that the page defines before its
// first section (so that every example can be typed as shown). "" when the
// command has no section.
std::string help_page(std::string_view command);

}  // namespace clyde::interp
