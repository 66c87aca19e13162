#include "interpreter/plot/plot_state.hpp"

namespace clyde::interp {

void PlotState::split(int rows, int cols, int select) {
  if (rows != rows_ || cols != cols_) {
    rows_ = rows;
    cols_ = cols;
    panels_.assign(static_cast<size_t>(rows * cols), PanelState{});
  }
  current_ = select - 1;
}

bool PlotState::empty() const {
  for (const PanelState& p : panels_)
    if (!p.curves.empty()) return false;
  return true;
}

Figure PlotState::figure(const std::deque<StoredRun>& runs) const {
  Figure f;
  f.rows = rows_;
  f.cols = cols_;
  const int latest = runs.empty() ? 0 : runs.back().number;
  for (const PanelState& p : panels_) {
    Panel panel;
    panel.title = p.title;
    panel.xrange = p.xrange;
    panel.yrange = p.yrange;
    panel.legend = p.legend;
    panel.marks = p.marks;
    bool phase = false;
    std::string against = "t";  // the independent variable's name: t, or omega for a Bode run
    for (const Curve& c : p.curves) {
      const StoredRun* run = nullptr;
      for (const StoredRun& r : runs)
        if (r.number == c.run) run = &r;
      if (!run) continue;
      const Results& res = *run->results;
      const int yc = res.column_of(c.y);
      const int xc = c.x ? res.column_of(*c.x) : -1;
      if (yc == -1 || (c.x && xc == -1)) continue;
      Series s;
      s.age = latest - c.run;
      s.points = res.points;
      s.label = res.column_name(yc) + (c.x ? "(" + res.column_name(xc) + ")" : std::string()) +
                (s.age > 0 ? " (run " + std::to_string(c.run) + ")" : std::string());
      for (size_t i = 0; i < res.rows(); ++i) {
        s.x.push_back(c.x ? res.value(i, xc) : res.time[i]);
        s.y.push_back(res.value(i, yc));
      }
      phase = phase || c.x.has_value();
      against = res.time_name;
      panel.log_x = panel.log_x || (res.log_x && !c.x);
      panel.series.push_back(std::move(s));
    }
    if (!panel.series.empty() && !phase) panel.xlabel = against;
    if (p.xlabel) panel.xlabel = *p.xlabel;
    if (p.ylabel) panel.ylabel = *p.ylabel;
    f.panels.push_back(std::move(panel));
  }
  return f;
}

}  // namespace clyde::interp
