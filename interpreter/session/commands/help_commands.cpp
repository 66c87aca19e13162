// HELP (the command reference, compiled in from docs/commands.md) and STOP.
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/command_table.hpp"
#include "interpreter/session/help_text.hpp"
#include "interpreter/system/block_doc.hpp"
#include "interpreter/text/terminal_markdown.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

void CommandRunner::help() {
  need_args(0, 1);
  if (cmd_.args.empty()) {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const CommandInfo& c : command_table()) rows.emplace_back(c.usage, c.summary);
    rows.emplace_back("macro NAME [ARG ...] ... end", "define a macro; run it by typing its name");
    s_.out() << two_columns(rows);
    if (!block_type_names().empty()) s_.out() << "blocks (syst NAME; help NAME describes one):\n" << block_list();
    return;
  }
  const std::string name = ast::lower(word(0));
  if (const CommandInfo* c = find_command(name); c || name == "macro") {
    // The command reference's own section, as docs/commands.md shows it.
    const std::string section = help_page(name);
    if (!section.empty())
      s_.out() << section;
    else
      s_.out() << c->usage << "\n  " << c->summary << '\n';
    return;
  }
  if (const BlockType* b = find_block_type(name)) {
    s_.out() << block_help(*b);  // generated from the block's declarations
    return;
  }
  std::vector<std::string> names;
  for (const CommandInfo& c : command_table()) names.emplace_back(c.name);
  for (const std::string& b : block_type_names()) names.push_back(b);
  fail_arg(0, "no command '" + name + "'" + did_you_mean(name, names));
}

void CommandRunner::stop() {
  need_args(0, 0);
  s_.request_stop();
}

}  // namespace clyde::interp
