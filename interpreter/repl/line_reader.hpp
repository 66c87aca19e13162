// The prompt's line reader on a terminal: emacs-style editing, Tab completion
// and a persistent history, through libedit (BSD licence, not GNU readline);
// Ctrl-C while typing discards the line instead of ending Clyde.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

// Candidates for completing the word that ends at `cursor` in `line` (the
// caller knows commands, variables, file names...). A candidate replaces the
// whole word, so it may differ from it in case or quoting.
using Completer = std::function<std::vector<std::string>(const std::string& line, size_t cursor)>;

// Where the word being completed begins: just after the last blank or one of
// : = , ; ( ) [ ] before `cursor`, or at an opening quote (" or ') not yet
// closed. '/', '.', '-' and '~' belong to the word, as in file names.
size_t completion_word_start(const std::string& line, size_t cursor);

// The entries of the directory named by `prefix` up to its last '/' (the
// current directory without one; a leading "~/" is $HOME) whose names start
// with the rest, each as `prefix`'s directory part + name, directories with a
// trailing '/'. Hidden entries only when the name typed starts with '.'.
// Sorted; names with blanks are returned as they are (the caller quotes).
std::vector<std::string> complete_file_names(const std::string& prefix);

// $CLYDE_HISTORY if set (empty: no history file), else $HOME/.clyde_history,
// else "".
std::string default_history_path();

class LineReader {
 public:
  // The prompt for a continuation line (unfinished input): read(continuation_prompt).
  static constexpr std::string_view continuation_prompt = "...> ";
  // Lines kept in memory and in the history file.
  static constexpr size_t history_limit = 1000;

  // Reads stdin, writes the prompt and the editing to stdout. `history_path`
  // "" keeps the history in memory only. May set LC_CTYPE from the
  // environment when it is "C" and the environment's is UTF-8 (libedit
  // decodes non-ASCII input only then).
  LineReader(std::string program_name, std::string history_path, Completer completer);
  ~LineReader();  // trims the history file to history_limit lines
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Shows `prompt` (std::cout and stdout are flushed first) and reads one
  // line with editing: arrows, Home/End, Ctrl-A/E/K/U/W/Y, Up/Down through the
  // history, Ctrl-R incremental search, Tab completion (a second Tab lists
  // the candidates). Returns the line without its newline, or nullopt on
  // Ctrl-D at an empty line, end of input or a read error (after ending the
  // line on the terminal).
  //
  // A non-blank line that differs from the previous history entry is added
  // to the history and appended to the history file at once.
  //
  // Signals, only for the duration of read(): SIGINT, SIGWINCH and SIGTSTP
  // are blocked except while waiting for a key, and have LineReader's own
  // handlers (SIGINT's unless it was ignored, SIGTSTP's only if it had the
  // default action); the caller's handlers and signal mask are restored
  // before read() returns. Ctrl-C discards the line typed so far, prints
  // "^C" and shows `prompt` again; read() does not return for it. Ctrl-Z
  // restores the terminal's modes, stops, and redraws the line on `fg`.
  std::optional<std::string> read(const std::string& prompt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clyde::interp
