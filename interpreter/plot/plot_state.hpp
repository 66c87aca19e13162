// The plot a session builds with PLOT, SHOW, ASHOW, AXES, SPLIT, TEXT,
// LEGEND and MARK:
// panels on a grid, each a list of curves that refer to stored runs by
// number, so that a curve of an earlier run stays (drawn lighter) when a new
// run is shown over it.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "interpreter/plot/figure.hpp"
#include "interpreter/run/results.hpp"

namespace clyde::interp {

// A kept run: its number (1, 2, ...) and results.
struct StoredRun {
  int number = 0;
  std::shared_ptr<const Results> results;
};

// A curve: stored variable `y` of run `run` against time, or against
// stored variable `x` (a phase plot, `plot y(x)`).
struct Curve {
  int run = 0;
  std::string y;
  std::optional<std::string> x;
};

struct PanelState {
  std::vector<Curve> curves;
  std::string title;
  std::optional<std::pair<double, double>> xrange, yrange;
  // Axis labels (AXES); unset: "t" under curves against time, none otherwise.
  std::optional<std::string> xlabel, ylabel;
  LegendPlace legend = LegendPlace::Auto;
  std::vector<Mark> marks;
};

class PlotState {
 public:
  PlotState() : panels_(1) {}

  // A new grid (clearing every panel when its shape changes); selects panel
  // `select` (1-based, row by row).
  void split(int rows, int cols, int select);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int selected() const { return current_ + 1; }
  PanelState& current() { return panels_[current_]; }
  bool empty() const;

  // The figure to draw from the kept runs; curves of runs no longer kept
  // are left out. The latest run's curves are labelled by name, earlier
  // ones "name (run N)".
  Figure figure(const std::deque<StoredRun>& runs) const;

 private:
  int rows_ = 1, cols_ = 1, current_ = 0;
  std::vector<PanelState> panels_;
};

}  // namespace clyde::interp
