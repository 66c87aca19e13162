#include "interpreter/session/help_text.hpp"

#include <cctype>
#include <sstream>
#include <vector>

namespace clyde::interp {

std::string help_section(std::string_view command) {
  const std::string_view md = commands_markdown();
  std::string out;
  bool in = false, code = false;
  size_t start = 0;
  while (start < md.size()) {
    size_t end = md.find('\n', start);
    if (end == std::string_view::npos) end = md.size();
    const std::string_view line = md.substr(start, end - start);
    start = end + 1;
    if (line.rfind("```", 0) == 0) {
      // Examples are shown indented, without their fences.
      code = !code;
      continue;
    }
    if (!code && line.rfind("## ", 0) == 0) {
      if (in) break;
      // "## for, next — loops": the words before the dash name the commands.
      std::string_view names = line.substr(3);
      if (auto dash = names.find("—"); dash != std::string_view::npos) names = names.substr(0, dash);
      std::string word;
      for (size_t i = 0; i <= names.size(); ++i) {
        const char c = i < names.size() ? names[i] : ' ';
        if (std::isalnum(static_cast<unsigned char>(c))) {
          word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else {
          if (word == command) in = true;
          word.clear();
        }
      }
    }
    if (in) out += (code ? "    " : "") + std::string(line) + "\n";
  }
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

}  // namespace clyde::interp
