// The `mq3` block: the thesis's MQValue listing as a native block.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

std::unique_ptr<interp::Block> make_mq3(const std::vector<std::string>& args, std::string& error);

}  // namespace clyde::blocks
