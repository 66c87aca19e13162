// What a plot shows, independent of how it is drawn: curves grouped in
// panels laid out on a grid. PLOT, SHOW, AXES, SPLIT and TEXT build one;
// gnuplot.hpp renders it to a window, the terminal or a file.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace clyde::interp {

struct Series {
  std::string label;          // legend text, shown literally; "" leaves it out of the legend
  std::vector<double> x, y;   // same length; NaN and inf leave a gap
  int age = 0;                // 0: the latest run; 1, 2, ...: earlier runs, drawn lighter
  // Index into the palette; -1: the series' position among the panel's series
  // of the same age, so that "theta2" and "theta2 (run -1)" share a hue.
  int colour = -1;
};

struct Panel {
  std::vector<Series> series;
  std::string title, xlabel, ylabel;
  // Fixed axes (AXES); unset: scaled to the data.
  std::optional<std::pair<double, double>> xrange, yrange;
};

struct Figure {
  int rows = 1, cols = 1;
  std::vector<Panel> panels;  // at most rows*cols, row-major; missing ones are drawn empty
  std::string title;
};

}  // namespace clyde::interp
