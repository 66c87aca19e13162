// A Figure and a Target in gnuplot's words: the checks a figure must pass,
// the `set terminal` line, the script that draws every panel and the data
// text of a series. Pure text; gnuplot.cpp runs what is made here.
#pragma once

#include <string>
#include <vector>

#include "interpreter/plot/figure.hpp"
#include "interpreter/plot/gnuplot.hpp"

namespace clyde::interp::gnuplot_detail {

// The terminal on standard output, as a Terminal target sees it; gnuplot.cpp
// asks the system, so that what is made here depends on its arguments only.
struct Console {
  int cols = 79, rows = 24;       // characters, less a line for the prompt
  int cell_w = 8, cell_h = 16;    // pixels of one character
  bool is_terminal = false;       // colours by default
  bool sixel = false;             // CLYDE_SIXEL=1: pictures instead of characters
};

// "" or a sentence saying why `figure` cannot be drawn.
std::string check(const Figure& figure);

// The `set terminal` line of a Terminal or File target; "" with `error` set
// for a file name whose extension names no format.
std::string file_or_text_terminal(const Target& target, const Console& console,
                                  std::string& error);
// The `set terminal` line of a window of gnuplot terminal `name` (qt, x11).
std::string window_terminal(const std::string& name, const Target& target);
// Whether a `set terminal` line draws in characters.
bool draws_characters(const std::string& terminal);

// See Gnuplot::script; `terminal` is the `set terminal` line.
std::string build_script(const Figure& figure, const std::string& terminal,
                         const std::vector<std::string>& data_files);
// A data file: one line `x y` a point, NaN for a value not finite.
std::string data_text(const Series& series);

}  // namespace clyde::interp::gnuplot_detail
