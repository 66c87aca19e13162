// Where things go in a panel, and the gnuplot settings each option of AXES,
// LEGEND and MARK produces: ranges padded off the frame, the legend in a
// corner no curve crosses (or room made above the curves), coinciding
// curves dashed, labels and marks as settings of their panel only.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/plot/gnuplot_script.hpp"
#include "interpreter/plot/panel_layout.hpp"

namespace clyde::test {
namespace {

using namespace interp;
using namespace interp::gnuplot_detail;

constexpr const char* kSvg = "set terminal svg size 800,600 noenhanced background rgb 'white'";

// y = f(t) sampled at 101 points over [0, 10].
template <class F>
Series curve(const std::string& label, F f) {
  Series s;
  s.label = label;
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i / 10.0);
    s.y.push_back(f(i / 10.0));
  }
  return s;
}

Panel panel_of(std::vector<Series> series) {
  Panel p;
  p.series = std::move(series);
  return p;
}

std::string script_of(const Panel& p, const char* terminal = kSvg) {
  Figure f;
  f.panels.push_back(p);
  std::vector<std::string> files;
  for (size_t i = 0; i < p.series.size(); ++i) files.push_back("d" + std::to_string(i));
  return build_script(f, terminal, files);
}

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// ---- ranges ----------------------------------------------------------------

TEST(PanelRanges, TimeSpansItsIntervalAndTheVerticalAxisIsPadded) {
  const auto [x, y] = panel_ranges(panel_of({curve("a", [](double t) { return 0.1 * t; }),
                                             curve("zero", [](double) { return 0.0; })}));
  EXPECT_DOUBLE_EQ(x.first, 0);
  EXPECT_DOUBLE_EQ(x.second, 10);
  // 5% of the span [0, 1] either side: the zero curve is off the frame.
  EXPECT_NEAR(y.first, -0.05, 1e-12);
  EXPECT_NEAR(y.second, 1.05, 1e-12);
}

TEST(PanelRanges, APhasePlotIsPaddedBothWaysAndAConstantGetsRoom) {
  Series circle;
  for (int i = 0; i <= 40; ++i) {
    circle.x.push_back(std::cos(i * M_PI / 20));
    circle.y.push_back(std::sin(i * M_PI / 20));
  }
  const auto [x, y] = panel_ranges(panel_of({circle}));
  EXPECT_NEAR(x.first, -1.1, 1e-12);
  EXPECT_NEAR(x.second, 1.1, 1e-12);
  const auto flat = panel_ranges(panel_of({curve("c", [](double) { return 3.0; })}));
  EXPECT_DOUBLE_EQ(flat.second.first, 2);
  EXPECT_DOUBLE_EQ(flat.second.second, 4);
  EXPECT_DOUBLE_EQ(panel_ranges(Panel{}).second.second, 1) << "no data: [0, 1]";
}

TEST(PanelRanges, FixedAxesStayAndTheOtherSpansTheDataWithinThem) {
  Panel p = panel_of({curve("t", [](double t) { return t; })});
  p.xrange = {{0, 2}};
  const auto [x, y] = panel_ranges(p);
  EXPECT_DOUBLE_EQ(x.second, 2);
  EXPECT_NEAR(y.second, 2.1, 1e-12) << "only the points in [0, 2] count";
}

// ---- the legend ------------------------------------------------------------

LegendPlace place_of(const Panel& p, int rows = 1) {
  auto ranges = panel_ranges(p);
  return legend_place(p, ranges, canvas_of(kSvg), rows, 1);
}

TEST(LegendPlace, AutoTakesAFreeCorner) {
  // Rising from 0 to 1: the top left and bottom right are free.
  EXPECT_EQ(place_of(panel_of({curve("rise", [](double t) { return t / 10; })})),
            LegendPlace::TopLeft);
  EXPECT_EQ(place_of(panel_of({curve("fall", [](double t) { return 1 - t / 10; })})),
            LegendPlace::TopRight);
  // A segment crossing the box counts even with no point inside it.
  Series line;
  line.label = "two points";
  line.x = {0, 10};
  line.y = {1, 0};
  EXPECT_EQ(place_of(panel_of({line})), LegendPlace::TopRight);
  line.y = {0, 1};
  EXPECT_EQ(place_of(panel_of({line})), LegendPlace::TopLeft);
  Panel marked = panel_of({curve("fall", [](double t) { return 1 - t / 10; })});
  marked.marks.push_back({true, 9.5, "late"});
  EXPECT_EQ(place_of(marked), LegendPlace::BottomLeft) << "the mark crosses the top right";
}

TEST(LegendPlace, WhenCurvesFillEveryCornerRoomIsMadeAboveThem) {
  const Panel p = panel_of({curve("wave", [](double t) { return std::sin(6 * t); })});
  auto ranges = panel_ranges(p);
  const double top = ranges.second.second;
  EXPECT_EQ(legend_place(p, ranges, canvas_of(kSvg), 1, 1), LegendPlace::TopRight);
  EXPECT_GT(ranges.second.second, top + 0.1);
  // A fixed vertical axis is kept: the legend goes below the plot.
  Panel fixed = p;
  fixed.yrange = {{-1, 1}};
  EXPECT_EQ(place_of(fixed), LegendPlace::Below);
}

TEST(LegendPlace, AChosenPlaceIsKeptAndNoLabelsMeanNoLegend) {
  Panel p = panel_of({curve("rise", [](double t) { return t; })});
  p.legend = LegendPlace::BottomRight;
  EXPECT_EQ(place_of(p), LegendPlace::BottomRight);
  p.legend = LegendPlace::Auto;
  p.series[0].label = "";
  EXPECT_EQ(place_of(p), LegendPlace::Off);
}

TEST(Canvas, SizesComeFromTheTerminalLine) {
  const Canvas svg = canvas_of(kSvg);
  EXPECT_DOUBLE_EQ(svg.width, 800);
  EXPECT_DOUBLE_EQ(svg.height, 600);
  const Canvas pdf = canvas_of("set terminal pdfcairo size 10in,5in noenhanced");
  EXPECT_DOUBLE_EQ(pdf.width, 720);
  const Canvas dumb = canvas_of("set terminal dumb size 79,24 nofeed noenhanced mono");
  EXPECT_DOUBLE_EQ(dumb.height, 24);
  EXPECT_DOUBLE_EQ(dumb.char_w, 1);
  // No size, or one unreadable: gnuplot's own 640 by 480.
  for (const char* line : {"set terminal svg", "set terminal svg size ,3", "set terminal svg size 8x6"}) {
    EXPECT_DOUBLE_EQ(canvas_of(line).width, 640) << line;
    EXPECT_DOUBLE_EQ(canvas_of(line).height, 480) << line;
  }
}

TEST(TicSteps, AShortPanelGetsFewerTicks) {
  const Canvas svg = canvas_of(kSvg);
  // 504 pixels of plot, 12.6 ticks of 2.5 lines: 5.8 rad in steps of 0.5.
  EXPECT_DOUBLE_EQ(y_tic_step({-3.5, 2.3}, svg, 1), 0.5);
  // Half the height: a 0.045 rad swing in steps of 0.01, not 0.005.
  EXPECT_DOUBLE_EQ(y_tic_step({-1.593, -1.548}, svg, 2), 0.01);
  EXPECT_NEAR(y_tic_step({0, 2e-3}, svg, 1), 2e-4, 1e-18);
  Panel p = panel_of({curve("rise", [](double t) { return t; })});
  EXPECT_TRUE(has(script_of(p), "set ytics 1\n")) << script_of(p);
}

// ---- coinciding curves -------------------------------------------------------

TEST(Coinciding, ACurveOnOneDrawnBeforeItIsDashed) {
  const Panel p = panel_of({curve("a", [](double t) { return t; }),
                            curve("zero", [](double) { return 0.0; }),
                            curve("also zero", [](double) { return 1e-4; }),
                            curve("zero again", [](double) { return 0.0; })});
  const std::vector<int> dash = coinciding(p, {0, 1, 2, 3}, {-0.5, 10.5});
  EXPECT_EQ(dash, (std::vector<int>{0, 0, 2, 3}));
  EXPECT_EQ(coinciding(p, {0, 1}, {-0.5, 10.5}), (std::vector<int>{0, 0}));
}

// ---- the script ---------------------------------------------------------------

TEST(Script, LegendPlacesBecomeKeySettings) {
  Panel p = panel_of({curve("rise", [](double t) { return t; })});
  const std::pair<LegendPlace, const char*> cases[] = {
      {LegendPlace::TopLeft, "set key inside top left opaque noautotitle\n"},
      {LegendPlace::BottomRight, "set key inside bottom right opaque noautotitle\n"},
      {LegendPlace::Outside, "set key outside right top vertical noautotitle\n"},
      {LegendPlace::Below, "set key below center horizontal noautotitle\n"},
      {LegendPlace::Off, "unset key\n"},
      {LegendPlace::Auto, "set key inside top left noautotitle\n"}};
  for (const auto& [place, setting] : cases) {
    p.legend = place;
    EXPECT_TRUE(has(script_of(p), setting)) << setting << script_of(p);
  }
  p.legend = LegendPlace::TopLeft;
  EXPECT_TRUE(has(script_of(p, "set terminal dumb size 79,24 nofeed noenhanced mono"),
                  "set key inside top left noautotitle\n"))
      << "no opaque box in characters";
}

TEST(Script, LabelsAndRangesAreSetPerPanel) {
  Panel p = panel_of({curve("zero", [](double) { return 0.0; })});
  p.xlabel = "t [s]";
  p.ylabel = "theta [rad]";
  const std::string s = script_of(p);
  EXPECT_TRUE(has(s, "set xlabel 't [s]'\nset ylabel 'theta [rad]'\n")) << s;
  EXPECT_TRUE(has(s, "set xrange [0:10]\nset yrange [-1:1]\n")) << s;
}

TEST(Script, MarksAreLinesWithTextAndOthersAreCleared) {
  Panel p = panel_of({curve("rise", [](double t) { return t; })});
  p.marks = {{true, 6.8, "not reproducible after 6.8 s"}, {false, 2.5, ""}, {true, 40, "away"}};
  const std::string s = script_of(p);
  EXPECT_TRUE(has(s, "unset arrow\nunset label\n")) << s;
  EXPECT_TRUE(has(s, "set arrow 1 from 6.8, graph 0 to 6.8, graph 1 nohead front")) << s;
  EXPECT_TRUE(has(s, "set label 1 'not reproducible after 6.8 s' at 6.8, graph 0.03 left rotate by 90"))
      << s;
  EXPECT_TRUE(has(s, "set arrow 2 from graph 0, first 2.5 to graph 1, first 2.5 nohead")) << s;
  EXPECT_FALSE(has(s, "set label 2")) << "the second mark has no text";
  EXPECT_FALSE(has(s, "away")) << "a mark outside the range is left out";
  EXPECT_TRUE(has(script_of(p, "set terminal dumb size 79,24 nofeed noenhanced mono"),
                  "set label 1 'not reproducible after 6.8 s' at 6.8, graph 0.5 left offset character 2, 0 front\n"))
      << "characters cannot turn";
  p.marks = {{true, NAN, ""}};
  Figure f;
  f.panels.push_back(p);
  EXPECT_EQ(check(f), "panel 1: a mark at NaN is not a position");
}

TEST(Script, ACoincidingCurveIsDrawnDashed) {
  const std::string s = script_of(panel_of({curve("theta2", [](double) { return 0.0; }),
                                            curve("theta3", [](double) { return 0.0; })}));
  EXPECT_TRUE(has(s, "lc rgb '#d55e00' dt 2 title 'theta3'")) << s;
  EXPECT_FALSE(has(s, "lc rgb '#0072b2' dt")) << s;
}

}  // namespace
}  // namespace clyde::test
