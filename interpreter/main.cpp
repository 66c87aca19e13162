// The clyde executable: runs command files in batch, -e command lines, or
// commands from stdin (a prompt when stdin is a terminal).
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/session.hpp"

namespace {

clyde::interp::Session* g_session = nullptr;

// Ctrl-C stops a running simulation (its results so far are kept);
// otherwise it ends Clyde as usual.
void on_interrupt(int sig) {
  if (g_session && g_session->simulating()) {
    g_session->interrupt_flag() = true;
    return;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void usage(std::ostream& o) {
  o << "usage: clyde [FILE.t ...] [-e COMMAND ...]\n"
       "  FILE.t      run a command file (or the macro it defines)\n"
       "  -e COMMAND  run one command line (may be repeated)\n"
       "  with neither, commands are read from stdin (a prompt on a terminal)\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  struct Item {
    bool command;
    std::string text;
  };
  std::vector<Item> items;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-e") {
      if (i + 1 >= argc) {
        std::cerr << "clyde: -e needs a command\n";
        usage(std::cerr);
        return 2;
      }
      items.push_back({true, argv[++i]});
    } else if (a == "-h" || a == "--help") {
      usage(std::cout);
      return 0;
    } else if (a.size() > 1 && a[0] == '-') {
      std::cerr << "clyde: unknown option '" << a << "'\n";
      usage(std::cerr);
      return 2;
    } else {
      items.push_back({false, a});
    }
  }

  clyde::blocks::register_all();
  clyde::interp::Session session(std::cout, std::cerr);
  g_session = &session;
  std::signal(SIGINT, on_interrupt);

  int e_count = 0;
  for (const Item& item : items) {
    const bool ok = item.command ? session.run_line(item.text, "-e", ++e_count)
                                 : session.run_script(item.text);
    std::cout.flush();
    if (!ok) return 1;
    if (session.stopped()) return 0;
  }
  if (!items.empty()) return 0;

  // Commands from stdin, one line at a time; an error does not end the
  // session, but the exit status remembers it.
  const bool terminal = isatty(STDIN_FILENO);
  bool ok = true;
  std::string line;
  for (int n = 1;; ++n) {
    if (terminal) std::cout << "> " << std::flush;
    if (!std::getline(std::cin, line)) break;
    ok = session.run_commands(std::make_shared<const clyde::Source>("<stdin>", line, n), true) && ok;
    std::cout.flush();
    if (session.stopped()) break;
  }
  if (terminal) std::cout << '\n';
  return ok ? 0 : 1;
}
