#include "interpreter/system/block_registry.hpp"

#include "interpreter/system/named_registry.hpp"

namespace clyde::interp {

void register_block(BlockType type) { NamedRegistry<BlockType>::add(std::move(type)); }

const BlockType* find_block_type(std::string_view lower_name) {
  return NamedRegistry<BlockType>::find(lower_name);
}

std::vector<std::string> block_type_names() { return NamedRegistry<BlockType>::names(); }

}  // namespace clyde::interp
