// Where things go in one panel, decided from its data before gnuplot sees
// it: the axis ranges (the data's extent, padded so that no curve lies on
// the frame), the legend's corner (one the curves leave free), and which
// curves coincide with one drawn before them (drawn dashed so that both
// show). Pure arithmetic; gnuplot_script.cpp turns it into settings.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "interpreter/plot/figure.hpp"

namespace clyde::interp::gnuplot_detail {

using Range = std::pair<double, double>;

// The drawing area of a whole figure: its size and a character's, in the
// same unit (pixels, or characters for text output).
struct Canvas {
  double width = 800, height = 600;
  double char_w = 8, line_h = 16;
};

// The canvas a `set terminal` line asks for (its `size W,H`; characters for
// dumb, points for pdf).
Canvas canvas_of(const std::string& terminal);

// The ranges a panel is drawn with. An axis AXES fixed keeps its range; the
// other spans the data within it (all the data when none is within, [0, 1]
// with no data, value +-1 for a constant). A vertical axis and a horizontal
// one whose values go back (a phase plot) get 5% of the span either side, so
// that a curve at the extreme, a zero curve say, stays off the frame; time
// spans exactly its interval.
std::pair<Range, Range> panel_ranges(const Panel& panel);

// The legend's place: `panel.legend` unless Auto, which picks the first of
// top right, top left, bottom right, bottom left whose legend box no curve
// or mark crosses; when there is none and the vertical axis is automatic,
// it raises the axis's top in `ranges` to make room above the curves and
// looks again; else Below. The box's size is estimated from the labels and
// the canvas shared by rows x cols panels.
LegendPlace legend_place(const Panel& panel, std::pair<Range, Range>& ranges,
                         const Canvas& canvas, int rows, int cols);

// The step of the vertical axis's ticks: 1, 2 or 5 times a power of ten,
// the smallest that leaves 2.5 lines of the canvas between tick labels in a
// panel of a grid `rows` high (gnuplot's own choice depends on the range
// alone and crowds a short panel).
double y_tic_step(const Range& yrange, const Canvas& canvas, int rows);

// For each series in `order` (indices into panel.series, as drawn): 0 when
// it differs from every series drawn before it, else 1 + how many of those
// it lies on (to within half a percent of the vertical span at every
// point): its dash pattern, so that a curve hidden under another shows.
std::vector<int> coinciding(const Panel& panel, const std::vector<size_t>& order,
                            const Range& yrange);

}  // namespace clyde::interp::gnuplot_detail
