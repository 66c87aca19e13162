#include "interpreter/system/block_registry.hpp"

#include <algorithm>
#include <cctype>

namespace clyde::interp {
namespace {

std::vector<BlockType>& registry() {
  static std::vector<BlockType> types;
  return types;
}

}  // namespace

void register_block(BlockType type) {
  for (char& c : type.name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto& r = registry();
  auto it = std::find_if(r.begin(), r.end(), [&](const BlockType& t) { return t.name == type.name; });
  if (it != r.end())
    *it = std::move(type);
  else
    r.push_back(std::move(type));
}

const BlockType* find_block_type(std::string_view lower_name) {
  for (const BlockType& t : registry())
    if (t.name == lower_name) return &t;
  return nullptr;
}

std::vector<std::string> block_type_names() {
  std::vector<std::string> out;
  for (const BlockType& t : registry()) out.push_back(t.name);
  return out;
}

}  // namespace clyde::interp
