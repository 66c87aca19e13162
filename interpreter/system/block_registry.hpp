// The registry through which the interpreter finds blocks by name, without
// including their headers.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

class Block;

// Makes a block from the arguments written after its name in `syst`
// (`arm(robot.dh,mq)` gives {"robot.dh", "mq"}), or says why it cannot.
using BlockFactory =
    std::function<std::unique_ptr<Block>(const std::vector<std::string>& args, std::string& error)>;

struct BlockType {
  std::string name = {};     // lower case, as `syst` names it
  std::string summary = {};  // one line, for `help` and `help BLOCK`
  BlockFactory make = {};
  std::string arguments = {};  // what `syst NAME(ARGS)` accepts, for `help BLOCK`; "" for none
};

void register_block(BlockType type);
const BlockType* find_block_type(std::string_view lower_name);
std::vector<std::string> block_type_names();

}  // namespace clyde::interp
