// Plotting through gnuplot: curves read back from the SVG land on the data,
// user text is shown literally and runs nothing, odd file names work, and
// failures say why. No test opens a window.
// std::regex trips GCC 12's -Wmaybe-uninitialized inside libstdc++ under
// AddressSanitizer (a false positive in the library's own code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/plot/gnuplot.hpp"

namespace clyde::test {
namespace {

using interp::Figure;
using interp::Gnuplot;
using interp::Output;
using interp::Panel;
using interp::Series;
using interp::Target;

namespace fs = std::filesystem;

// ---- reading gnuplot's SVG back --------------------------------------------

struct Point {
  double x, y;
};
struct Rect {
  double left, top, right, bottom;
};
// One plot element (`<g id="gnuplot_plot_N">`): its strokes and texts.
struct Curve {
  size_t panel;                             // index of the plot border drawn before it
  std::vector<std::vector<Point>> strokes;  // subpaths, the key sample first
  std::string colour;                       // "rgb(0, 114, 178)"
  std::string width;                        // stroke-width of the enclosing group
  std::vector<std::string> texts;
};
struct Svg {
  std::vector<Rect> borders;
  std::vector<Curve> curves;
  std::vector<std::string> texts;  // every <text>, XML entities resolved
};

std::string unescape_xml(std::string s) {
  static const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::strlen(from), to);
  return s;
}

std::vector<std::vector<Point>> subpaths(const std::string& d) {
  std::vector<std::vector<Point>> out;
  static const std::regex step(R"(([ML])\s*(-?[0-9.]+),(-?[0-9.]+))");
  for (std::sregex_iterator it(d.begin(), d.end(), step), end; it != end; ++it) {
    if ((*it)[1] == "M" || out.empty()) out.emplace_back();
    out.back().push_back({std::stod((*it)[2]), std::stod((*it)[3])});
  }
  return out;
}

std::vector<std::string> texts_in(const std::string& s) {
  std::vector<std::string> out;
  static const std::regex text(R"(<text>([^<]*)</text>)");
  for (std::sregex_iterator it(s.begin(), s.end(), text), end; it != end; ++it)
    out.push_back(unescape_xml((*it)[1]));
  return out;
}

Svg parse_svg(const std::string& svg) {
  Svg out;
  out.texts = texts_in(svg);
  // The plot border: a closed rectangle, drawn before the panel's curves.
  const std::string xy = "([0-9.]+),([0-9.]+)";
  static const std::regex border("d='M" + xy + " L" + xy + " L" + xy + " L" + xy +
                                 " L[0-9.]+,[0-9.]+ Z");
  std::vector<std::pair<size_t, Rect>> borders;
  std::vector<size_t> drawn;  // every border drawing, where a plot element ends
  for (std::sregex_iterator it(svg.begin(), svg.end(), border), end; it != end; ++it) {
    const double x0 = std::stod((*it)[1]), y0 = std::stod((*it)[2]);
    const double x1 = std::stod((*it)[5]), y1 = std::stod((*it)[6]);
    const Rect r{std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1)};
    drawn.push_back(static_cast<size_t>(it->position()));
    // gnuplot draws each border twice, below and above the curves.
    if (!borders.empty() && borders.back().second.left == r.left &&
        borders.back().second.top == r.top && borders.back().second.right == r.right &&
        borders.back().second.bottom == r.bottom)
      continue;
    borders.push_back({static_cast<size_t>(it->position()), r});
    out.borders.push_back(r);
  }
  const std::string open = "<g id=\"gnuplot_plot_";
  static const std::regex width(R"re(stroke-width="([0-9.]+)")re");
  for (size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    // A plot element runs to the next one or to the border drawn on top.
    size_t close = std::min(svg.find(open, at + 1), svg.size());
    for (size_t b : drawn)
      if (b > at) close = std::min(close, b);
    const std::string group = svg.substr(at, close - at);
    Curve c;
    c.panel = 0;
    for (size_t b = 0; b < borders.size(); ++b)
      if (borders[b].first < at) c.panel = b;
    c.texts = texts_in(group);
    // <path stroke='rgb(...)'  d='M ...'>, found by hand: a regex's [^']*
    // recurses once a character in libstdc++, and a long curve overflows
    // the stack under AddressSanitizer.
    const std::string tag = "<path stroke='";
    for (size_t p = group.find(tag); p != std::string::npos; p = group.find(tag, p + 1)) {
      const size_t colour_end = group.find('\'', p + tag.size());
      const size_t d = group.find("d='", colour_end);
      const size_t d_end = d == std::string::npos ? d : group.find('\'', d + 3);
      if (colour_end == std::string::npos || d_end == std::string::npos) break;
      const std::string colour = group.substr(p + tag.size(), colour_end - p - tag.size());
      if (colour.rfind("rgb(", 0) != 0) continue;
      c.colour = std::regex_replace(colour, std::regex(" +"), " ");
      for (auto& s : subpaths(group.substr(d + 3, d_end - d - 3))) c.strokes.push_back(std::move(s));
      // The stroke width sits on the <g> that encloses the path.
      const std::string before = group.substr(0, p);
      for (auto wi = std::sregex_iterator(before.begin(), before.end(), width);
           wi != std::sregex_iterator(); ++wi)
        c.width = (*wi)[1];
    }
    out.curves.push_back(std::move(c));
  }
  return out;
}

// The data points of a curve with a legend entry: its first stroke is the
// key sample.
std::vector<Point> data_points(const Curve& c) {
  std::vector<Point> out;
  for (size_t s = 1; s < c.strokes.size(); ++s)
    out.insert(out.end(), c.strokes[s].begin(), c.strokes[s].end());
  return out;
}

// Where (x, y) lands in `r` when the axes span [x0, x1] and [y0, y1].
Point to_pixels(const Rect& r, double x, double y, double x0, double x1, double y0, double y1) {
  return {r.left + (x - x0) / (x1 - x0) * (r.right - r.left),
          r.bottom - (y - y0) / (y1 - y0) * (r.bottom - r.top)};
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// ---- figures -----------------------------------------------------------------

Series parabola() {
  Series s;
  s.label = "x^2";
  for (int i = 0; i < 50; ++i) {
    const double x = i / 49.0;
    s.x.push_back(x);
    s.y.push_back(x * x);
  }
  return s;
}

Series falling() {
  Series s;
  s.label = "1 - x/2";
  for (int i = 0; i <= 20; ++i) {
    s.x.push_back(i / 20.0);
    s.y.push_back(1 - i / 40.0);
  }
  return s;
}

Panel unit_panel(std::vector<Series> series) {
  Panel p;
  p.series = std::move(series);
  p.xrange = {{0, 1}};
  p.yrange = {{0, 1}};
  return p;
}

Figure one_panel(Panel p) {
  Figure f;
  f.panels.push_back(std::move(p));
  return f;
}

Target file(const fs::path& path) {
  Target t;
  t.kind = Output::File;
  t.path = path.string();
  return t;
}

Target text(int width, int height, bool colour) {
  Target t;
  t.kind = Output::Terminal;
  t.width = width;
  t.height = height;
  t.colour = colour;
  return t;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = "/tmp/clyde-plot-test-XXXXXX";
    ASSERT_NE(mkdtemp(name.data()), nullptr);
    dir_ = name;
    for (const char* v : {"TMPDIR", "PATH", "CLYDE_SIXEL"})
      if (const char* s = std::getenv(v)) saved_.emplace_back(v, s);
      else saved_.emplace_back(v, std::nullopt);
    ::unsetenv("CLYDE_SIXEL");
    if (needs_gnuplot_ && !Gnuplot::find()) GTEST_SKIP() << "gnuplot is not installed";
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_)
      if (value) ::setenv(name.c_str(), value->c_str(), 1);
      else ::unsetenv(name.c_str());
    std::filesystem::remove_all(dir_);
  }
  std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  Svg render_svg(const Figure& f) {
    const fs::path out = dir_ / "figure.svg";
    const std::string error = gnuplot_.render(f, file(out));
    EXPECT_EQ(error, "");
    return parse_svg(read(out));
  }

  bool needs_gnuplot_ = true;
  fs::path dir_;
  Gnuplot gnuplot_;
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// Refusals that come before gnuplot runs, or from a stand-in.
class PlotRefusals : public PlotTest {
 protected:
  PlotRefusals() { needs_gnuplot_ = false; }
};

// ---- SVG -------------------------------------------------------------------------

TEST_F(PlotTest, SvgCurvesLieOnTheData) {
  Panel p = unit_panel({parabola(), falling()});
  p.title = "squares";
  const Svg svg = render_svg(one_panel(p));
  ASSERT_EQ(svg.borders.size(), 1u);
  ASSERT_EQ(svg.curves.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const Series& s = p.series[k];
    const Curve& c = svg.curves[k];
    EXPECT_TRUE(contains(c.texts, s.label)) << "legend of " << s.label;
    const std::vector<Point> points = data_points(c);
    ASSERT_EQ(points.size(), s.x.size()) << s.label;
    for (size_t i = 0; i < points.size(); ++i) {
      const Point want = to_pixels(svg.borders[0], s.x[i], s.y[i], 0, 1, 0, 1);
      EXPECT_NEAR(points[i].x, want.x, 1.0) << s.label << " point " << i;
      EXPECT_NEAR(points[i].y, want.y, 1.0) << s.label << " point " << i;
    }
  }
  EXPECT_NE(svg.curves[0].colour, svg.curves[1].colour);
  EXPECT_TRUE(contains(svg.texts, "squares"));
}

TEST_F(PlotTest, SvgEarlierRunsAreLighterAndThinnerAndBeneath) {
  Series now = parabola(), before = parabola();
  now.label = "theta1";
  before.label = "theta1 (run -1)";
  before.age = 1;
  for (double& y : before.y) y *= 0.5;
  const Svg svg = render_svg(one_panel(unit_panel({now, before})));
  ASSERT_EQ(svg.curves.size(), 2u);
  // Drawn first, so that the latest run lies on top.
  const Curve& old = svg.curves[0];
  const Curve& latest = svg.curves[1];
  EXPECT_TRUE(contains(old.texts, "theta1 (run -1)"));
  EXPECT_TRUE(contains(latest.texts, "theta1"));
  int a[3], b[3];
  ASSERT_EQ(std::sscanf(latest.colour.c_str(), "rgb(%d, %d, %d)", &a[0], &a[1], &a[2]), 3);
  ASSERT_EQ(std::sscanf(old.colour.c_str(), "rgb(%d, %d, %d)", &b[0], &b[1], &b[2]), 3);
  EXPECT_GT(b[0] + b[1] + b[2], a[0] + a[1] + a[2]) << latest.colour << " vs " << old.colour;
  // Same hue: the strongest channel of the latest run stays the strongest.
  const int strongest = static_cast<int>(std::max_element(a, a + 3) - a);
  EXPECT_EQ(std::max_element(b, b + 3) - b, strongest);
  EXPECT_LT(std::stod(old.width), std::stod(latest.width));
}

TEST_F(PlotTest, SvgSplitTwoByOneGivesTwoPlotAreas) {
  Figure f;
  f.rows = 2;
  f.title = "two panels";
  Panel top = unit_panel({parabola()}), bottom = unit_panel({falling()});
  top.title = "upper";
  bottom.title = "lower";
  f.panels = {top, bottom};
  const Svg svg = render_svg(f);
  ASSERT_EQ(svg.borders.size(), 2u);
  EXPECT_LE(svg.borders[0].bottom, svg.borders[1].top);
  ASSERT_EQ(svg.curves.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const Curve& c = svg.curves[k];
    EXPECT_EQ(c.panel, k);
    const Series& s = f.panels[k].series[0];
    const std::vector<Point> points = data_points(c);
    ASSERT_EQ(points.size(), s.x.size());
    for (size_t i = 0; i < points.size(); ++i) {
      const Point want = to_pixels(svg.borders[k], s.x[i], s.y[i], 0, 1, 0, 1);
      EXPECT_NEAR(points[i].x, want.x, 1.0);
      EXPECT_NEAR(points[i].y, want.y, 1.0);
    }
  }
  for (const char* t : {"two panels", "upper", "lower"}) EXPECT_TRUE(contains(svg.texts, t)) << t;
}

TEST_F(PlotTest, SvgEmptyPanelsAndGapsAreDrawn) {
  Figure f;
  f.cols = 4;  // the fourth panel is not given at all
  Panel empty;
  empty.title = "empty";
  Panel undrawable;
  Series nan;
  nan.label = "never defined";
  nan.x = {0, 1, 2};
  nan.y = {NAN, NAN, INFINITY};
  undrawable.series = {nan};
  Panel away;  // AXES far from the data, y left to scale itself
  away.series = {parabola()};
  away.xrange = {{10, 20}};
  f.panels = {empty, undrawable, away};
  const Svg svg = render_svg(f);
  EXPECT_EQ(svg.borders.size(), 4u);
  EXPECT_TRUE(contains(svg.texts, "empty"));
  EXPECT_TRUE(contains(svg.texts, "never defined"));

  Series gap = parabola();
  gap.y[25] = NAN;
  gap.x[30] = -INFINITY;
  const Svg gapped = render_svg(one_panel(unit_panel({gap})));
  ASSERT_EQ(gapped.curves.size(), 1u);
  EXPECT_EQ(gapped.curves[0].strokes.size(), 4u);  // key sample, then three pieces
  EXPECT_EQ(data_points(gapped.curves[0]).size(), 48u);
}

// The legend, read back from gnuplot's drawing: its sample lines lie clear
// of every data point, in the corner the curves leave free or above them.
TEST_F(PlotTest, SvgTheLegendIsClearOfTheCurves) {
  const auto key_and_data = [](const Svg& svg, double& key_top, double& key_bottom,
                               double& key_left, std::vector<Point>& data) {
    key_top = INFINITY, key_bottom = -INFINITY, key_left = INFINITY;
    for (const Curve& c : svg.curves) {
      for (const Point& p : c.strokes.at(0)) {
        key_top = std::min(key_top, p.y), key_bottom = std::max(key_bottom, p.y);
        key_left = std::min(key_left, p.x);
      }
      for (const Point& p : data_points(c)) data.push_back(p);
    }
  };
  // Rising: the top right is taken, the top left free.
  Series rise = parabola();
  rise.label = "rising";
  Panel p;
  p.series = {rise};
  Svg svg = render_svg(one_panel(p));
  double top, bottom, left;
  std::vector<Point> data;
  key_and_data(svg, top, bottom, left, data);
  ASSERT_EQ(svg.borders.size(), 1u);
  EXPECT_LT(left, (svg.borders[0].left + svg.borders[0].right) / 2) << "the key is on the left";
  // A wave fills every corner: the axis is raised and the key sits above.
  Series wave;
  wave.label = "wave";
  for (int i = 0; i <= 400; ++i) {
    wave.x.push_back(i / 40.0);
    wave.y.push_back(std::sin(i / 10.0));
  }
  p.series = {wave, rise};
  svg = render_svg(one_panel(p));
  data.clear();
  key_and_data(svg, top, bottom, left, data);
  ASSERT_FALSE(data.empty());
  for (const Point& d : data) ASSERT_GT(d.y, bottom + 4) << "a point at " << d.x << "," << d.y;
}

TEST_F(PlotTest, UserTextIsShownLiterallyAndRunsNothing) {
  const std::string pwned = (dir_ / "pwned").string();
  const std::string evil = "a'b\"c\\`touch " + pwned + "`$HOME @{} & ^_ \\U+0041 <x> %s";
  const std::string injection = "x'\nsystem('touch " + pwned + "2')\nprint '";
  Panel p = unit_panel({parabola(), falling()});
  p.title = evil;
  p.xlabel = "'" + evil;                   // a quote first
  p.series[0].label = "''" + evil + "'''";  // quotes in a row
  p.series[1].label = "'";
  p.ylabel = injection;
  Figure f = one_panel(p);
  f.title = evil + " figure";
  const Svg svg = render_svg(f);
  for (const std::string& t : {evil, p.xlabel, p.series[0].label, p.series[1].label, f.title})
    EXPECT_TRUE(contains(svg.texts, t)) << t;
  // A line break in a label starts a new line of text, nothing more.
  EXPECT_TRUE(contains(svg.texts, "x'"));
  EXPECT_TRUE(contains(svg.texts, "system('touch " + pwned + "2')"));
  EXPECT_FALSE(fs::exists(pwned));
  EXPECT_FALSE(fs::exists(pwned + "2"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "only figure.svg";
}

TEST_F(PlotRefusals, QuotedStringsKeepEveryByte) {
  using interp::gnuplot_quote;
  EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quote("it's"), "'it'.\"'\".'s'");
  EXPECT_EQ(gnuplot_quote("''"), "''.\"'\".''.\"'\".''");
  EXPECT_EQ(gnuplot_quote("a\"b\\c`d`$e@f"), "'a\"b\\c`d`$e@f'");
  EXPECT_EQ(gnuplot_quote("one\ntwo"), "'one'.\"\\012\".'two'");
  EXPECT_EQ(gnuplot_quote("\\U+0041"), "'\\'.'U+0041'");
  const std::string script =
      gnuplot_.script(one_panel(unit_panel({parabola()})), file("x.svg"), {"/tmp/it's data"});
  EXPECT_NE(script.find("set termoption noenhanced"), std::string::npos);
  EXPECT_NE(script.find("plot '/tmp/it'.\"'\".'s data' using 1:2"), std::string::npos) << script;
  EXPECT_NE(script.find("title 'x^2' noenhanced"), std::string::npos) << script;
}

// ---- files -------------------------------------------------------------------------

TEST_F(PlotTest, PngAndPdfFilesHaveTheirMagicBytes) {
  const Figure f = one_panel(unit_panel({parabola()}));
  const fs::path png = dir_ / "fig.PNG", pdf = dir_ / "fig.pdf";
  ASSERT_EQ(gnuplot_.render(f, file(png)), "");
  ASSERT_EQ(gnuplot_.render(f, file(pdf)), "");
  EXPECT_EQ(read(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
}

TEST_F(PlotTest, FileNamesWithSpacesQuotesAndNewlinesWork) {
  const std::string odd = "''it's a \"plot\" '' \\ $HOME `x` ü\nline'";
  const fs::path tmp = dir_ / ("tmp " + odd);
  const fs::path out = dir_ / (odd + ".svg");
  fs::create_directories(tmp);
  ::setenv("TMPDIR", tmp.c_str(), 1);  // the data and script files go here
  Panel p = unit_panel({parabola()});
  ASSERT_EQ(gnuplot_.render(one_panel(p), file(out)), "");
  const Svg svg = parse_svg(read(out));
  ASSERT_EQ(svg.curves.size(), 1u);
  EXPECT_EQ(data_points(svg.curves[0]).size(), 50u);
  EXPECT_TRUE(fs::is_empty(tmp)) << "temporary files are removed";
}

TEST_F(PlotRefusals, FileErrorsSayWhy) {
  const Figure f = one_panel(unit_panel({parabola()}));
  EXPECT_EQ(gnuplot_.render(f, file(dir_ / "fig.jpg")),
            "cannot tell the format of '" + (dir_ / "fig.jpg").string() +
                "' from its extension: use .svg, .png or .pdf");
  EXPECT_EQ(gnuplot_.render(f, file(dir_ / "no such dir" / "fig.svg")),
            "cannot write '" + (dir_ / "no such dir" / "fig.svg").string() +
                "': No such file or directory");
}

TEST_F(PlotRefusals, BadFiguresAreRefused) {
  Figure f;
  f.rows = 2;
  f.panels.resize(3);
  EXPECT_EQ(gnuplot_.render(f, file(dir_ / "f.svg")),
            "the figure has 3 panels, but a 2x1 layout has room for 2");
  Panel flat = unit_panel({});
  flat.yrange = {{1, 1}};
  EXPECT_EQ(gnuplot_.render(one_panel(flat), file(dir_ / "f.svg")),
            "panel 1: the y axis range [1, 1] is empty");
  Series ragged = parabola();
  ragged.y.pop_back();
  EXPECT_EQ(gnuplot_.render(one_panel(unit_panel({ragged})), file(dir_ / "f.svg")),
            "series 'x^2' has 50 x values but 49 y values");
}

// ---- the terminal ------------------------------------------------------------------

TEST_F(PlotTest, TerminalTextShowsTheCurve) {
  Panel p = unit_panel({parabola()});
  p.series[0].label = "theta1";
  std::string out;
  ASSERT_EQ(gnuplot_.render_text(one_panel(p), text(60, 20, false), out), "");
  EXPECT_NE(out.find("theta1"), std::string::npos) << out;
  EXPECT_GE(std::count(out.begin(), out.end(), '*'), 20) << out;
  EXPECT_EQ(out.find('\x1b'), std::string::npos);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 20) << out;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 60u) << line;

  std::string coloured;
  ASSERT_EQ(gnuplot_.render_text(one_panel(p), text(60, 20, true), coloured), "");
  EXPECT_NE(coloured.find("\x1b["), std::string::npos);

  std::ostringstream stream;
  ASSERT_EQ(gnuplot_.render(one_panel(p), text(40, 12, false), stream), "");
  EXPECT_NE(stream.str().find('*'), std::string::npos);
}

// ---- gnuplot missing or failing ------------------------------------------------------

TEST_F(PlotRefusals, MissingGnuplotSaysHowToInstallIt) {
  Gnuplot missing("/nonexistent/gnuplot");
  const Figure f = one_panel(unit_panel({parabola()}));
  EXPECT_EQ(missing.render(f, file(dir_ / "f.svg")),
            "gnuplot is not installed (Debian package gnuplot-nox)");
  std::string out;
  EXPECT_EQ(missing.render_text(f, text(60, 20, false), out),
            "gnuplot is not installed (Debian package gnuplot-nox)");
  EXPECT_FALSE(fs::exists(dir_ / "f.svg"));

  ::setenv("PATH", dir_.c_str(), 1);
  EXPECT_EQ(Gnuplot::find(), std::nullopt);
  Gnuplot on_path;
  EXPECT_EQ(on_path.render(f, file(dir_ / "f.svg")),
            "gnuplot is not installed (Debian package gnuplot-nox)");
}

TEST_F(PlotRefusals, GnuplotErrorsBecomeSentences) {
  // A stand-in that fails the way gnuplot does on a bad script.
  const fs::path fake = dir_ / "gnuplot";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "echo 'plot NaN notitle' >&2\n"
                         "echo '                ^' >&2\n"
                         "echo '\"/tmp/clyde-plot-x\" line 6: all points y value undefined!' >&2\n"
                         "exit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  Gnuplot failing(fake.string());
  EXPECT_EQ(failing.render(one_panel(unit_panel({parabola()})), file(dir_ / "f.svg")),
            "gnuplot: all points y value undefined!");
  EXPECT_FALSE(fs::exists(dir_ / "f.svg"));
}

}  // namespace
}  // namespace clyde::test
