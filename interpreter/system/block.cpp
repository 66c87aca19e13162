#include "interpreter/system/block.hpp"

#include <algorithm>
#include <cctype>

namespace clyde::interp {
namespace {

std::vector<BlockType>& registry() {
  static std::vector<BlockType> types;
  return types;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

int Block::find(std::string_view name) const {
  const std::string key = lower(name);
  for (size_t i = 0; i < variables_.size(); ++i)
    if (lower(variables_[i].name) == key) return static_cast<int>(i);
  return -1;
}

int Block::add(BlockVariable v) {
  variables_.push_back(std::move(v));
  return static_cast<int>(variables_.size()) - 1;
}

int Block::add_state(std::string name, double initial, std::string unit, std::string doc,
                     std::string derivative_name, bool output) {
  const int s = add({std::move(name), BlockVarKind::State, initial, true, unit, doc, -1, output});
  const int d = add({std::move(derivative_name), BlockVarKind::Derivative, 0, false,
                     unit.empty() ? "1/s" : unit + "/s", "derivative of " + variables_[s].name, s,
                     false});
  variables_[s].paired = d;
  return s;
}

void Block::add_unit(std::vector<int> reads, std::vector<int> writes) {
  units_.push_back({std::move(reads), std::move(writes)});
}

void register_block(BlockType type) {
  type.name = lower(type.name);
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
