#include "lang/ast.hpp"

#include <cctype>

namespace clyde::ast {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

Name make_name(std::string text, uint32_t offset) {
  Name n;
  n.key = lower(text);
  n.text = std::move(text);
  n.offset = offset;
  return n;
}

}  // namespace clyde::ast
