// Tab completion at the prompt: command and macro names for the first word;
// after it, what the command takes -- variables of the loaded model, file
// names, block names, command names for `help`.
#pragma once

#include <string>
#include <vector>

#include "interpreter/session/session.hpp"

namespace clyde::interp {

std::vector<std::string> complete(const Session& session, const std::string& line, size_t cursor);

}  // namespace clyde::interp
