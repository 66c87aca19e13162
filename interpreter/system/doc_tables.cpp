#include "interpreter/system/doc_tables.hpp"

#include "interpreter/system/block_doc.hpp"

namespace clyde::interp {
namespace {

constexpr std::string_view kBegin = "<!-- tables of block ";
constexpr std::string_view kBeginTail = ": generated, do not edit -->";

}  // namespace

std::string begin_marker(std::string_view block) {
  return std::string(kBegin) + std::string(block) + std::string(kBeginTail);
}

std::string end_marker(std::string_view block) {
  return "<!-- end of tables of block " + std::string(block) + " -->";
}

std::vector<std::string> blocks_with_tables(std::string_view md) {
  std::vector<std::string> out;
  for (size_t at = md.find(kBegin); at != std::string_view::npos; at = md.find(kBegin, at + 1)) {
    const size_t name = at + kBegin.size();
    const size_t tail = md.find(kBeginTail, name);
    if (tail == std::string_view::npos) break;
    out.emplace_back(md.substr(name, tail - name));
  }
  return out;
}

std::optional<std::string> tables_in(std::string_view md, std::string_view block) {
  const std::string begin = begin_marker(block);
  const size_t b = md.find(begin);
  if (b == std::string_view::npos) return std::nullopt;
  const size_t from = b + begin.size();
  const size_t e = md.find(end_marker(block), from);
  if (e == std::string_view::npos) return std::nullopt;
  return std::string(md.substr(from, e - from));
}

std::string with_tables(std::string_view md, std::string_view block, std::string_view tables) {
  const std::string begin = begin_marker(block);
  const size_t b = md.find(begin);
  if (b == std::string_view::npos) return std::string(md);
  const size_t from = b + begin.size();
  const size_t e = md.find(end_marker(block), from);
  if (e == std::string_view::npos) return std::string(md);
  return std::string(md.substr(0, from)) + std::string(tables) + std::string(md.substr(e));
}

std::string generated_tables(std::string_view block) {
  const BlockType* type = find_block_type(block);
  if (!type) return "";
  std::string error;
  const std::unique_ptr<Block> b = default_instance(*type, error);
  if (!b) return "";
  return "\n\n" + tables_as_markdown(block_tables(*b)) + "\n";
}

}  // namespace clyde::interp
