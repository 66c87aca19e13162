#include "lang/ast.hpp"

#include <cctype>

namespace clyde::ast {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

Name make_name(std::string text, uint32_t offset) {
  Name n;
  n.key = lower(text);
  n.text = std::move(text);
  n.offset = offset;
  return n;
}

}  // namespace clyde::ast
