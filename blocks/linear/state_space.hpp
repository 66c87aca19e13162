// The `ss` block: a state-space model from its matrices, given inline
// (`ss(0 1; -5 -2, 0; 1, 1 0)`, D zero when left out) or in a file
// (`ss(plant.ss)`, matrix_text.hpp's layout).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

std::unique_ptr<interp::Block> make_ss(const std::vector<std::string>& args, std::string& error);

}  // namespace clyde::blocks
