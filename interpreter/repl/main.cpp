// The clyde executable: runs command files in batch, -e command lines, or
// commands from stdin (a prompt when stdin is a terminal).
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/repl/completion.hpp"
#include "interpreter/repl/line_reader.hpp"
#include "interpreter/session/session.hpp"

namespace {

clyde::interp::Session* g_session = nullptr;

// Ctrl-C while commands run stops them: a simulation keeps its results so
// far, a macro stops at its next command; a second Ctrl-C before they notice
// ends Clyde. At the prompt the line reader handles Ctrl-C itself.
void on_interrupt(int sig) {
  if (g_session && !g_session->interrupt_flag().load()) {
    g_session->interrupt_flag() = true;
    return;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void usage(std::ostream& o) {
  o << "usage: clyde [FILE.t ...] [-e COMMAND ...]\n"
       "       clyde dyngen FILE [ne|le] [text|latex|system FILE.t|motion FILE.t|cpp FILE.cpp]\n"
       "       clyde dyngen ritz N [horizontal] [text|latex|system FILE.t|motion FILE.t]\n"
       "  FILE.t      run a command file (or the macro it defines)\n"
       "  -e COMMAND  run one command line (may be repeated)\n"
       "  with neither, commands are read from stdin (a prompt on a terminal)\n"
       "  --version   print Clyde's version\n"
       "  --help      print this\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  struct Item {
    bool command;
    std::string text;
  };
  std::vector<Item> items;
  // `clyde dyngen ARGS`: the dyngen command once, then exit (its status).
  if (argc >= 2 && std::string(argv[1]) == "dyngen") {
    std::string line = "dyngen";
    for (int i = 2; i < argc; ++i) line += std::string(" ") + argv[i];
    clyde::blocks::register_all();
    clyde::interp::Session session(std::cout, std::cerr);
    const bool ok = session.run_line(line, "clyde dyngen", 1);
    std::cout.flush();
    return ok ? 0 : 1;
  }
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
    } else if (a == "--version") {
      std::cout << "Clyde " CLYDE_VERSION "\n";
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
  bool ok = true;
  if (isatty(STDIN_FILENO)) {
    // The prompt: line editing, history and completion. The reader is
    // scoped so that it saves and trims the history on the way out.
    clyde::interp::LineReader reader(
        "clyde", clyde::interp::default_history_path(),
        [&](const std::string& l, size_t c) { return clyde::interp::complete(session, l, c); });
    std::cout << "Clyde " CLYDE_VERSION " \u2014 help for commands, stop to leave\n";
    for (int n = 1;; ++n) {
      const auto line = reader.read(session.defining_macro()
                                        ? std::string(clyde::interp::LineReader::continuation_prompt)
                                        : "> ");
      if (!line) break;  // Ctrl-D: read() has ended the line
      ok = session.run_commands(std::make_shared<const clyde::Source>("<stdin>", *line, n), true) && ok;
      std::cout.flush();
      if (session.stopped()) break;
    }
    return ok ? 0 : 1;
  }
  std::string line;
  for (int n = 1; std::getline(std::cin, line); ++n) {
    ok = session.run_commands(std::make_shared<const clyde::Source>("<stdin>", line, n), true) && ok;
    std::cout.flush();
    if (session.stopped()) break;
  }
  return ok ? 0 : 1;
}
