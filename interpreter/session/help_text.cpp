#include "interpreter/session/help_text.hpp"

#include "interpreter/text/terminal_markdown.hpp"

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
    if (line.rfind("```", 0) == 0) code = !code;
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
    if (in) out += std::string(line) + "\n";
  }
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

namespace {

struct ExampleFile {
  std::string name, text;  // "decay.t" and its lines
};

// The ```clyde file=NAME blocks before the first section: the systems the
// examples of every section may use.
std::vector<ExampleFile> shared_example_files() {
  const std::string_view md = commands_markdown();
  std::vector<ExampleFile> files;
  const size_t first_section = md.find("\n## ");
  size_t at = 0;
  while ((at = md.find("```clyde file=", at)) != std::string_view::npos && at < first_section) {
    const size_t name_end = md.find('\n', at);
    const size_t end = md.find("\n```", name_end);
    if (name_end == std::string_view::npos || end == std::string_view::npos) break;
    files.push_back({std::string(md.substr(at + 14, name_end - at - 14)),
                     std::string(md.substr(name_end + 1, end - name_end))});
    at = end + 4;
  }
  return files;
}

// Whether `word` occurs in `text` as a whole word.
bool has_word(const std::string& text, const std::string& word) {
  auto is_name = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const size_t end = at + word.size();
    if ((at == 0 || !is_name(text[at - 1])) && (end >= text.size() || !is_name(text[end]))) return true;
  }
  return false;
}

}  // namespace

std::string help_page(std::string_view command) {
  std::string section = help_section(command);
  if (section.empty()) return "";
  std::string uses;
  for (const ExampleFile& f : shared_example_files()) {
    const std::string stem = f.name.substr(0, f.name.rfind('.'));
    if (has_word(section, "syst " + stem) && section.find("file=" + f.name) == std::string::npos)
      uses += "\n```clyde file=" + f.name + "\n" + f.text + "```\n";
  }
  if (!uses.empty()) section += "\nThe examples load this file:\n" + uses;
  return render_markdown(section);
}

}  // namespace clyde::interp
