// Drawing a Figure with gnuplot: the script it is given, the process that
// runs it (started without a shell; one long-lived process keeps windows
// open), and gnuplot's errors turned into sentences.
#pragma once

#include <iostream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/plot/figure.hpp"

namespace clyde::interp {

enum class Output { Window, Terminal, File };

struct Target {
  Output kind = Output::Window;
  // File: the format follows the extension, .svg .png or .pdf (any case).
  std::string path;
  // Terminal: characters (default: the terminal's size less a line for the
  // prompt, else 79x24);
  // File and Window: pixels (default 800x600; a window: gnuplot's default).
  int width = 0, height = 0;
  // Terminal: ANSI colours; unset: when standard output is a terminal.
  std::optional<bool> colour;
};

// `text` as a gnuplot string expression that yields exactly these bytes:
// single-quoted pieces (no backslash escapes, no backquote substitution, no
// macros) joined by `.`; each quote and control character comes from a
// double-quoted piece holding only it ("'", "\012").
std::string gnuplot_quote(std::string_view text);

class Gnuplot {
 public:
  // `executable` empty: the gnuplot found on PATH when first needed.
  explicit Gnuplot(std::string executable = {});
  ~Gnuplot();
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;

  // The gnuplot executable on PATH, or nullopt.
  static std::optional<std::string> find();

  // Draws `figure`; returns "" or a sentence saying why not. A window stays
  // open after the call and the next render reuses it; Terminal output goes
  // to `text_out`; Window falls back to Terminal without qt or x11 and a
  // display.
  std::string render(const Figure& figure, const Target& target,
                     std::ostream& text_out = std::cout);
  // Terminal output into `text` (dumb characters, or sixel with
  // CLYDE_SIXEL=1); a File target gives the file's bytes without writing it.
  std::string render_text(const Figure& figure, const Target& target, std::string& text);

  // The script for `figure`; data_files[i] holds the i-th series of the
  // figure counted panel by panel (two columns x y, NaN for gaps). File
  // output goes to gnuplot's standard output. Throws std::invalid_argument
  // for a file name of no known format or too few data files.
  std::string script(const Figure& figure, const Target& target,
                     const std::vector<std::string>& data_files) const;

 private:
  struct Window;

  std::string executable(std::string& error);
  bool has_terminal(const std::string& name);
  // `terminal`: the `set terminal` line of a window.
  std::string render_window(const Figure& figure, const std::string& terminal);

  std::string executable_;
  std::optional<std::vector<std::string>> terminals_;  // asked once
  std::unique_ptr<Window> window_;                     // the long-lived process
};

}  // namespace clyde::interp
