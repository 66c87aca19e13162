// What a plot shows, independent of how it is drawn: curves grouped in
// panels laid out on a grid. PLOT, SHOW, AXES, SPLIT, TEXT, LEGEND and MARK
// build one; gnuplot.hpp renders it to a window, the terminal or a file.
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
  bool points = false;  // drawn as markers (a pole-zero map), not joined
};

// Where a panel's legend goes. Auto: the corner inside the plot that the
// curves leave free, else below the plot.
enum class LegendPlace { Auto, TopLeft, TopRight, BottomLeft, BottomRight, Outside, Below, Off };

// A straight line across the plot with a note: at x = `at` (vertical line,
// `across_x`) or at y = `at` (horizontal line), e.g. where a chaotic
// trajectory stops being reproducible.
struct Mark {
  bool across_x = true;
  double at = 0;
  std::string text;
};

struct Panel {
  std::vector<Series> series;
  std::string title, xlabel, ylabel;
  // Fixed axes (AXES); unset: the data's extent, the vertical one padded so
  // that no curve lies on the frame.
  std::optional<std::pair<double, double>> xrange, yrange;
  LegendPlace legend = LegendPlace::Auto;
  std::vector<Mark> marks;
  // A logarithmic horizontal axis (a Bode plot's frequency); its x values
  // must then be positive.
  bool log_x = false;
};

struct Figure {
  int rows = 1, cols = 1;
  std::vector<Panel> panels;  // at most rows*cols, row-major; missing ones are drawn empty
  std::string title;
};

}  // namespace clyde::interp
