#include "interpreter/plot/panel_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace clyde::interp::gnuplot_detail {
namespace {

bool finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

bool within(const std::optional<Range>& r, double v) {
  return !r || (v >= std::min(r->first, r->second) && v <= std::max(r->first, r->second));
}

// [lo, hi] of the values `pick` takes at the finite points `keep` accepts.
template <class Pick, class Keep>
std::optional<Range> extent(const Panel& panel, Pick pick, Keep keep) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : panel.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!finite(s.x[i], s.y[i]) || !keep(s.x[i], s.y[i])) continue;
      const double v = pick(s.x[i], s.y[i]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (!(lo <= hi)) return std::nullopt;
  return Range{lo, hi};
}

// Whether every series' x values never decrease: time, or another
// independent variable, which the axis spans exactly.
bool x_is_independent(const Panel& panel) {
  for (const Series& s : panel.series) {
    double last = -INFINITY;
    for (double x : s.x) {
      if (!std::isfinite(x)) continue;
      if (x < last) return false;
      last = x;
    }
  }
  return true;
}

Range finish(std::optional<Range> r, bool pad) {
  if (!r) return {0, 1};
  if (r->first == r->second) return {r->first - 1, r->second + 1};
  const double margin = pad ? 0.05 * (r->second - r->first) : 0;
  return {r->first - margin, r->second + margin};
}

// Whether the segment a-b (graph coordinates) crosses the box [x0,x1]x[y0,y1]
// (Liang-Barsky clipping).
bool crosses(double ax, double ay, double bx, double by, double x0, double y0, double x1,
             double y1) {
  const double dx = bx - ax, dy = by - ay;
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

Canvas canvas_of(const std::string& terminal) {
  Canvas c;
  c.width = 640, c.height = 480;  // gnuplot's own window size
  // " size W,H" or " size Win,Hin" (pdf: inches of 72 points).
  if (const size_t at = terminal.find(" size "); at != std::string::npos) {
    const char* p = terminal.c_str() + at + 6;
    char* end = nullptr;
    const double w = std::strtod(p, &end);
    const bool inches = std::strncmp(end, "in", 2) == 0;
    p = end + (inches ? 2 : 0);
    if (end != terminal.c_str() + at + 6 && *p == ',') {
      const double h = std::strtod(p + 1, &end);
      if (end != p + 1 && w > 0 && h > 0) {
        const double unit = inches ? 72 : 1;
        c.width = w * unit;
        c.height = h * unit;
      }
    }
  }
  if (terminal.rfind("set terminal dumb", 0) == 0) c.char_w = c.line_h = 1;
  return c;
}

std::pair<Range, Range> panel_ranges(const Panel& panel) {
  const auto px = [](double x, double) { return x; };
  const auto py = [](double, double y) { return y; };
  const auto any = [](double, double) { return true; };
  Range x;
  if (panel.xrange) {
    x = *panel.xrange;
  } else {
    auto e = extent(panel, px, [&](double, double y) { return within(panel.yrange, y); });
    if (!e) e = extent(panel, px, any);
    x = finish(e, !x_is_independent(panel));
  }
  Range y;
  if (panel.yrange) {
    y = *panel.yrange;
  } else {
    const std::optional<Range> xr = x;
    auto e = extent(panel, py, [&](double vx, double) { return within(xr, vx); });
    if (!e) e = extent(panel, py, any);
    y = finish(e, true);
  }
  return {x, y};
}

LegendPlace legend_place(const Panel& panel, std::pair<Range, Range>& ranges,
                         const Canvas& canvas, int rows, int cols) {
  if (panel.legend != LegendPlace::Auto) return panel.legend;
  size_t entries = 0, widest = 0;
  for (const Series& s : panel.series)
    if (!s.label.empty()) ++entries, widest = std::max(widest, s.label.size());
  if (entries == 0) return LegendPlace::Off;
  // The plot area: the panel less gnuplot's margins (tick labels and the
  // axis label on the left, title, tick labels and axis label around).
  const double area_w = std::max(canvas.width / cols - 12 * canvas.char_w, canvas.char_w);
  const double area_h = std::max(canvas.height / rows - 6 * canvas.line_h, canvas.line_h);
  // gnuplot's key: the text, a sample line and gaps of some characters, a
  // line a label and a margin above and below.
  const double w = (static_cast<double>(widest) + 11) * canvas.char_w / area_w;
  const double h = (static_cast<double>(entries) + 1.5) * canvas.line_h / area_h;
  if (w >= 1 || h >= 0.5) return LegendPlace::Below;
  const auto free = [&](double x0, double y0) {
    // Named references, not a structured binding: clang 14 cannot capture those.
    const Range& xr = ranges.first;
    const Range& yr = ranges.second;
    const auto gx = [&](double v) { return (v - xr.first) / (xr.second - xr.first); };
    const auto gy = [&](double v) { return (v - yr.first) / (yr.second - yr.first); };
    const double x1 = x0 + w, y1 = y0 + h;
    for (const Series& s : panel.series) {
      bool have = false;
      double ax = 0, ay = 0;
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!finite(s.x[i], s.y[i])) {
          have = false;
          continue;
        }
        const double bx = gx(s.x[i]), by = gy(s.y[i]);
        if (have ? crosses(ax, ay, bx, by, x0, y0, x1, y1)
                 : bx >= x0 && bx <= x1 && by >= y0 && by <= y1)
          return false;
        ax = bx, ay = by, have = true;
      }
    }
    for (const Mark& m : panel.marks) {
      const double g = m.across_x ? gx(m.at) : gy(m.at);
      if (m.across_x ? g >= x0 && g <= x1 : g >= y0 && g <= y1) return false;
    }
    return true;
  };
  const auto corner = [&]() -> std::optional<LegendPlace> {
    if (free(1 - w, 1 - h)) return LegendPlace::TopRight;
    if (free(0, 1 - h)) return LegendPlace::TopLeft;
    if (free(1 - w, 0)) return LegendPlace::BottomRight;
    if (free(0, 0)) return LegendPlace::BottomLeft;
    return std::nullopt;
  };
  if (auto c = corner()) return *c;
  // The curves fill every corner: an automatic vertical axis makes room
  // above them, as high as the legend.
  if (!panel.yrange) {
    Range& y = ranges.second;
    y.second += (y.second - y.first) * h / (1 - h);
    if (auto c = corner()) return *c;
  }
  return LegendPlace::Below;
}

double y_tic_step(const Range& y, const Canvas& canvas, int rows) {
  const double area_h = std::max(canvas.height / rows - 6 * canvas.line_h, canvas.line_h);
  const double ticks = std::max(area_h / (2.5 * canvas.line_h), 2.0);
  const double raw = std::fabs(y.second - y.first) / ticks;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw * (1 - 1e-9)) return m * power;
  return 10 * power;
}

std::vector<int> coinciding(const Panel& panel, const std::vector<size_t>& order,
                            const Range& yrange) {
  const double tolerance = 0.005 * std::fabs(yrange.second - yrange.first);
  const auto same = [&](const Series& a, const Series& b) {
    if (a.x.size() != b.x.size() || a.y.size() != b.y.size()) return false;
    bool any = false;
    for (size_t i = 0; i < a.x.size() && i < a.y.size(); ++i) {
      const bool fa = finite(a.x[i], a.y[i]), fb = finite(b.x[i], b.y[i]);
      if (fa != fb) return false;
      if (!fa) continue;
      if (a.x[i] != b.x[i] || std::fabs(a.y[i] - b.y[i]) > tolerance) return false;
      any = true;
    }
    return any;
  };
  std::vector<int> dash(order.size(), 0);
  for (size_t k = 0; k < order.size(); ++k) {
    int under = 0;
    for (size_t j = 0; j < k; ++j)
      if (same(panel.series[order[k]], panel.series[order[j]])) ++under;
    dash[k] = under == 0 ? 0 : under + 1;
  }
  return dash;
}

}  // namespace clyde::interp::gnuplot_detail
