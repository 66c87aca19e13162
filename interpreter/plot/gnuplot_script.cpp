// Figure and Target into gnuplot text. User text reaches gnuplot only inside
// string literals that nothing expands, with enhanced text off; data is
// written as plain numbers, for files the script names.
#include "interpreter/plot/gnuplot_script.hpp"

#include "interpreter/plot/panel_layout.hpp"
#include "interpreter/text/number_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace clyde::interp {
namespace gnuplot_detail {
namespace {

constexpr int kFileWidth = 800, kFileHeight = 600;

// ---- text --------------------------------------------------------------

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Length of the valid UTF-8 sequence starting at text[i], or 0.
size_t utf8_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = byte(0);
  const size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                   : c >= 0xe0 && c <= 0xef ? 3
                   : c >= 0xf0 && c <= 0xf4 ? 4
                                            : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((byte(k) & 0xc0) != 0x80) return 0;
  // Overlong forms, UTF-16 surrogates and code points above U+10FFFF.
  if ((c == 0xe0 && byte(1) < 0xa0) || (c == 0xed && byte(1) >= 0xa0) ||
      (c == 0xf0 && byte(1) < 0x90) || (c == 0xf4 && byte(1) >= 0x90))
    return 0;
  return n;
}

// Text to be shown: gnuplot copies label bytes into its output as they are,
// and an SVG holding a control character or broken UTF-8 is not XML, so
// those become '?'. Line breaks and tabs stay; carriage returns go.
std::string printable(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\n' || c == '\t' || (c >= 0x20 && c != 0x7f)) out += static_cast<char>(c);
      else if (c != '\r') out += '?';
      ++i;
    } else if (size_t n = utf8_length(text, i)) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

std::string label(std::string_view text) { return gnuplot_quote(printable(text)); }

// Shortest text that reads back as the same double.
std::string number(double x) {
  if (!std::isfinite(x)) return "NaN";  // gnuplot skips the point
  return format_number(x);
}

// ---- colours -----------------------------------------------------------

// Okabe-Ito's colour-blind-safe set without its yellow, plus a brown.
constexpr unsigned kPalette[] = {0x0072b2, 0xd55e00, 0x009e73, 0xcc79a7,
                                 0xe69f00, 0x56b4e9, 0x000000, 0x8c564b};
constexpr unsigned kFaded = 0xd0;  // the light grey earlier runs tend to

// Run `age` back: 40% of the way to light grey, then 64%, 78%, ...
std::string shade(int index, int age) {
  const unsigned base = kPalette[static_cast<unsigned>(index) % std::size(kPalette)];
  const double t = 1 - std::pow(0.6, std::max(age, 0));
  char buf[16];
  unsigned channel[3];
  for (int k = 0; k < 3; ++k) {
    const double c = (base >> (16 - 8 * k)) & 0xff;
    channel[k] = static_cast<unsigned>(std::lround(c + (kFaded - c) * t));
  }
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", channel[0], channel[1], channel[2]);
  return buf;
}

// ---- points, ranges, legend and marks ---------------------------------------

bool has_finite_point(const Series& s) {
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

std::string check_range(const std::optional<Range>& r, const char* axis, size_t panel) {
  if (!r) return "";
  if (!std::isfinite(r->first) || !std::isfinite(r->second) || r->first == r->second)
    return "panel " + std::to_string(panel + 1) + ": the " + axis + " axis range [" +
           number(r->first) + ", " + number(r->second) + "] is empty";
  return "";
}

std::string set_range(const char* axis, const std::pair<double, double>& r) {
  return std::string("set ") + axis + "range [" + number(r.first) + ":" + number(r.second) +
         "]\n";
}

// The key's settings. A corner the user chose may have curves beneath, which
// `opaque` hides; one chosen automatically is free.
std::string key_setting(LegendPlace place, bool chosen, bool dumb) {
  const std::string inside = chosen && !dumb ? " opaque noautotitle\n" : " noautotitle\n";
  switch (place) {
    case LegendPlace::TopLeft: return "set key inside top left" + inside;
    case LegendPlace::TopRight: return "set key inside top right" + inside;
    case LegendPlace::BottomLeft: return "set key inside bottom left" + inside;
    case LegendPlace::BottomRight: return "set key inside bottom right" + inside;
    case LegendPlace::Outside: return "set key outside right top vertical noautotitle\n";
    case LegendPlace::Below: return "set key below center horizontal noautotitle\n";
    case LegendPlace::Auto:
    case LegendPlace::Off: break;
  }
  return "unset key\n";
}

// A mark within the drawn ranges: a dotted grey line across the plot and its
// text beside it, on a white ground behind the curves (the ground hides the
// grid, never data):
// along a vertical line on its right (across it in characters), above
// a horizontal one at its left.
std::string mark_settings(const Panel& panel, const Range& xr, const Range& yr, bool dumb) {
  std::string s = "unset arrow\nunset label\n";
  const auto inside = [](const Range& r, double v) {
    return v >= std::min(r.first, r.second) && v <= std::max(r.first, r.second);
  };
  int tag = 1;
  for (const Mark& m : panel.marks) {
    if (!inside(m.across_x ? xr : yr, m.at)) continue;
    const std::string at = number(m.at), id = std::to_string(tag++);
    const std::string line = dumb ? " nohead front\n" : " nohead front dt 2 lw 1.5 lc rgb '#555555'\n";
    if (m.across_x)
      s += "set arrow " + id + " from " + at + ", graph 0 to " + at + ", graph 1" + line;
    else
      s += "set arrow " + id + " from graph 0, first " + at + " to graph 1, first " + at + line;
    if (m.text.empty()) continue;
    const std::string ground = dumb ? " front\n" : " back boxed textcolor rgb '#333333'\n";
    if (m.across_x && dumb)  // characters cannot turn: across, halfway up
      s += "set label " + id + " " + label(m.text) + " at " + at +
           ", graph 0.5 left offset character 2, 0" + ground;
    else if (m.across_x)  // upwards from the bottom, on the side of what comes after
      s += "set label " + id + " " + label(m.text) + " at " + at +
           ", graph 0.03 left rotate by 90 offset character 1.5, 0" + ground;
    else
      s += "set label " + id + " " + label(m.text) + " at graph 0.02, first " + at +
           " left offset character 0, 0.8" + ground;
  }
  return s;
}

std::string size_option(int w, int h) {
  return " size " + std::to_string(w) + "," + std::to_string(h);
}

std::string text_setting(const char* what, const std::string& text) {
  if (text.empty()) return std::string("unset ") + what + "\n";
  return std::string("set ") + what + " " + label(text) + "\n";
}

}  // namespace

// ---- checks --------------------------------------------------------------

std::string check(const Figure& f) {
  if (f.rows < 1 || f.cols < 1 || f.rows > 16 || f.cols > 16)
    return "a figure needs 1 to 16 rows and columns, not " + std::to_string(f.rows) + "x" +
           std::to_string(f.cols);
  const size_t room = static_cast<size_t>(f.rows * f.cols);
  if (f.panels.size() > room)
    return "the figure has " + std::to_string(f.panels.size()) + " panels, but a " +
           std::to_string(f.rows) + "x" + std::to_string(f.cols) + " layout has room for " +
           std::to_string(room);
  for (size_t p = 0; p < f.panels.size(); ++p) {
    for (const Series& s : f.panels[p].series)
      if (s.x.size() != s.y.size())
        return "series '" + s.label + "' has " + std::to_string(s.x.size()) + " x values but " +
               std::to_string(s.y.size()) + " y values";
    if (auto e = check_range(f.panels[p].xrange, "x", p); !e.empty()) return e;
    if (auto e = check_range(f.panels[p].yrange, "y", p); !e.empty()) return e;
    for (const Mark& m : f.panels[p].marks)
      if (!std::isfinite(m.at))
        return "panel " + std::to_string(p + 1) + ": a mark at " + number(m.at) +
               " is not a position";
  }
  return "";
}

// ---- devices -----------------------------------------------------------

std::string file_or_text_terminal(const Target& t, const Console& console, std::string& error) {
  if (t.kind == Output::Terminal) {
    const int cols = t.width > 0 ? t.width : console.cols,
              rows = t.height > 0 ? t.height : console.rows;
    if (console.sixel)
      return "set terminal sixelgd" + size_option(cols * console.cell_w, rows * console.cell_h) +
             " noenhanced";
    const bool colour = t.colour ? *t.colour : console.is_terminal;
    return "set terminal dumb" + size_option(cols, rows) + " nofeed noenhanced" +
           (colour ? " ansi" : " mono");
  }
  const int w = t.width > 0 ? t.width : kFileWidth, h = t.height > 0 ? t.height : kFileHeight;
  const std::string ext = lower(std::filesystem::path(t.path).extension().string());
  if (ext == ".svg")
    return "set terminal svg" + size_option(w, h) + " noenhanced background rgb 'white'";
  if (ext == ".png")
    return "set terminal pngcairo" + size_option(w, h) + " noenhanced background rgb 'white'";
  if (ext == ".pdf")  // a pixel is taken as a PostScript point, so text keeps its size
    return "set terminal pdfcairo size " + number(w / 72.0) + "in," + number(h / 72.0) +
           "in noenhanced";
  error = t.path.empty() ? std::string("no file name given for the plot")
                         : "cannot tell the format of '" + t.path +
                               "' from its extension: use .svg, .png or .pdf";
  return "";
}

std::string window_terminal(const std::string& name, const Target& t) {
  std::string line = "set terminal " + name + " 0 persist noenhanced title 'Clyde'";
  if (t.width > 0 && t.height > 0) line += size_option(t.width, t.height);
  return line;
}

bool draws_characters(const std::string& terminal) {
  return terminal.rfind("set terminal dumb", 0) == 0;
}

// ---- the script ----------------------------------------------------------

std::string build_script(const Figure& f, const std::string& terminal,
                         const std::vector<std::string>& data_files) {
  size_t total = 0;
  for (const Panel& p : f.panels) total += p.series.size();
  if (data_files.size() < total)
    throw std::invalid_argument("gnuplot script: " + std::to_string(total) + " series but " +
                                std::to_string(data_files.size()) + " data files");

  // A previous failed render may have left the window process in multiplot.
  std::string s = "# Clyde figure\nunset multiplot\nreset\nset encoding utf8\n";
  s += terminal + "\n";
  // Enhanced text would read @ ^ _ { } & \ in labels as markup.
  s += "set termoption noenhanced\n";
  s += "set multiplot layout " + std::to_string(f.rows) + "," + std::to_string(f.cols);
  if (!f.title.empty()) s += " title " + label(f.title);
  s += "\n";
  // The text of marks stands on a white ground, drawn before the curves.
  s += "set style textbox opaque noborder margins 1, 1\n";

  const bool dumb = draws_characters(terminal);
  const Canvas canvas = canvas_of(terminal);
  size_t file = 0;
  const Panel empty;
  for (size_t p = 0; p < static_cast<size_t>(f.rows * f.cols); ++p) {
    const Panel& panel = p < f.panels.size() ? f.panels[p] : empty;
    s += "# panel " + std::to_string(p + 1) + "\n";
    s += text_setting("title", panel.title) + text_setting("xlabel", panel.xlabel) +
         text_setting("ylabel", panel.ylabel);
    std::pair<Range, Range> ranges = panel_ranges(panel);
    const LegendPlace place = legend_place(panel, ranges, canvas, f.rows, f.cols);
    const auto& [xr, yr] = ranges;
    // Settings carry over between the panels of a multiplot: say it each time.
    s += panel.log_x ? "set logscale x\n" : "unset logscale x\n";
    s += set_range("x", xr) + set_range("y", yr);
    s += "set ytics " + number(y_tic_step(yr, canvas, f.rows)) + "\n";
    // In characters a grid is a field of dots that hides the curves.
    s += dumb ? "unset grid\n" : "set grid lc rgb '#dddddd'\n";
    s += key_setting(place, panel.legend != LegendPlace::Auto, dumb);
    s += mark_settings(panel, xr, yr, dumb);

    // Colours by position among series of the same age; earlier runs are
    // drawn first so that the latest lies on top.
    struct Item {
      const Series* series;
      std::string file, colour;
    };
    std::vector<Item> items;
    std::vector<int> next_of_age;
    for (const Series& x : panel.series) {
      const size_t age = static_cast<size_t>(std::max(x.age, 0));
      if (next_of_age.size() <= age) next_of_age.resize(age + 1, 0);
      const int index = x.colour >= 0 ? x.colour : next_of_age[age]++;
      items.push_back({&x, data_files[file++], shade(index, x.age)});
    }
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.series->age > b.series->age; });
    std::vector<size_t> order;
    for (const Item& item : items) order.push_back(static_cast<size_t>(item.series - panel.series.data()));
    const std::vector<int> dash = coinciding(panel, order, yr);

    std::vector<std::string> clauses;
    // Something drawn must come first: gnuplot 5.4 fails an assertion on a
    // plot of key entries alone.
    if (std::none_of(items.begin(), items.end(),
                     [](const Item& i) { return has_finite_point(*i.series); }))
      clauses.push_back("NaN notitle");  // axes only
    for (size_t k = 0; k < items.size(); ++k) {
      const Item& item = items[k];
      const Series& x = *item.series;
      // A curve on one drawn before it is dashed, so that both colours show.
      // Markers cycle x, o, square, triangle (a pole-zero map's poles and zeros).
      static const char* const kMarkers[] = {"2", "6", "4", "8"};
      const std::string style =
          (x.points ? " with points pt " + std::string(kMarkers[k % 4]) + " ps 1.5 lw " : " with lines lw ") +
          std::string(x.age > 0 ? "1" : "2") + " lc rgb '" + item.colour + "'" +
          (dash[k] && !x.points ? " dt " + std::to_string(dash[k]) : std::string());
      const std::string title =
          x.label.empty() ? " notitle" : " title " + label(x.label) + " noenhanced";
      if (has_finite_point(x))
        clauses.push_back(gnuplot_quote(item.file) + " using 1:2" + style + title);
      else if (!x.label.empty())  // nothing to draw, but the legend still names it
        clauses.push_back("keyentry" + style + title);
    }
    s += "plot ";
    for (size_t i = 0; i < clauses.size(); ++i) s += (i ? ", \\\n     " : "") + clauses[i];
    s += "\n";
  }
  s += "unset multiplot\n";
  return s;
}

std::string data_text(const Series& s) {
  std::string out;
  out.reserve(s.x.size() * 24);
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    out += number(s.x[i]);
    out += ' ';
    out += number(s.y[i]);
    out += '\n';
  }
  return out;
}

}  // namespace gnuplot_detail

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\'') {
      // Doubling fails where a literal starts with a quote or quotes run
      // together (gnuplot 5.4 reads '''' as two empty strings), so each
      // quote comes from a double-quoted piece.
      out += "'.\"'\".'";
    } else if (c == 0) {
      // No path or C string holds one; gnuplot would end the string there.
    } else if (c < 0x20 || c == 0x7f) {
      // A raw line break would end the command; "\ooo" is only read in
      // double quotes, where nothing else of ours ever goes.
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += "'.\"";
      out += buf;
      out += "\".'";
    } else if (c == '\\' && i + 1 < text.size() && (text[i + 1] == 'U' || text[i + 1] == 'u')) {
      // gnuplot 6 reads \U+hhhh even in single quotes; apart, they stay text.
      out += "\\'.'";
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  return out;
}

}  // namespace clyde::interp
