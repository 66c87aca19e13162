// A tiny program around LineReader for the pty tests: completes a fixed word
// list and file names, echoes each line as "got: LINE", and has a SIGINT
// handler of its own, like clyde's, to show that read() leaves it alone.
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "interpreter/repl/line_reader.hpp"

namespace {

volatile sig_atomic_t g_program_sigint = 0;

// The program's own handler: reached only outside LineReader::read.
void on_sigint(int) {
  g_program_sigint = 1;
  const char message[] = "program handler\n";
  (void)!write(STDOUT_FILENO, message, sizeof message - 1);
}

// Waits for a SIGINT to reach the program's handler.
void wait_for_sigint() {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &old);
  g_program_sigint = 0;
  std::cout << "waiting" << std::endl;
  while (!g_program_sigint) sigsuspend(&old);
  sigprocmask(SIG_SETMASK, &old, nullptr);
}

std::vector<std::string> complete(const std::string& line, size_t cursor) {
  static const std::vector<std::string> words = {"simu",   "store",  "syst",     "stop",
                                                 "theta1", "theta2", "thetadot1"};
  const size_t start = clyde::interp::completion_word_start(line, cursor);
  const std::string word = line.substr(start, cursor - start);
  const bool quoted = !word.empty() && word[0] == '"';
  const std::string bare = quoted ? word.substr(1) : word;
  std::vector<std::string> out;
  if (!quoted)
    for (const std::string& w : words)
      if (w.starts_with(bare)) out.push_back(w);
  // The caller's part of file-name completion: quoting names with blanks (a
  // directory's quote stays open, so that completion can go on inside it).
  for (const std::string& name : clyde::interp::complete_file_names(bare)) {
    if (!quoted && name.find(' ') == std::string::npos)
      out.push_back(name);
    else
      out.push_back('"' + name + (name.ends_with('/') ? "" : "\""));
  }
  return out;
}

}  // namespace

int main() {
  std::signal(SIGINT, on_sigint);
  clyde::interp::LineReader reader("line_reader_demo", clyde::interp::default_history_path(),
                                   complete);
  std::string pending;  // a line ending in '\' continues on the next
  while (auto line = reader.read(pending.empty() ? "demo> "
                                                 : std::string(reader.continuation_prompt))) {
    if (line->ends_with('\\')) {
      pending += line->substr(0, line->size() - 1);
      continue;
    }
    const std::string text = pending + *line;
    pending.clear();
    if (text == "!wait") {
      wait_for_sigint();
      continue;
    }
    std::cout << "got: " << text << std::endl;
  }
  std::cout << "bye" << std::endl;
  return 0;
}
