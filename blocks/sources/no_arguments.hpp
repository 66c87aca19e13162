// The factory of a block that takes no `syst` arguments: its parameters are
// set with `par`, so `syst sq=square` is all it needs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks::sources {

template <class B>
interp::BlockFactory without_arguments(std::string name) {
  return [name](const std::vector<std::string>& args, std::string& error) -> std::unique_ptr<interp::Block> {
    if (!args.empty()) {
      error = name + " takes no arguments; set its parameters with par";
      return nullptr;
    }
    return std::make_unique<B>();
  };
}

}  // namespace clyde::blocks::sources
