// The plotting commands: PLOT, SHOW, ASHOW build the current panel from
// stored variables of the kept runs; AXES, SPLIT and TEXT shape it; HCOPY
// writes it to a file. The figure is drawn on the screen after each change
// when Clyde runs on a terminal (or as CLYDE_PLOT says).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/session/command_runner.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/argument_forms.hpp"
#include "lang/ast.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

void CommandRunner::draw() {
  // CLYDE_PLOT=window|terminal|none; by default a window or the terminal
  // when stdout is a terminal, nothing in batch runs (HCOPY still writes).
  const char* env = std::getenv("CLYDE_PLOT");
  const std::string mode = env ? ast::lower(env) : (isatty(STDOUT_FILENO) ? "window" : "none");
  if (mode != "window" && mode != "terminal" && mode != "none")
    fail(cmd_.offset, "CLYDE_PLOT is '" + std::string(env) + "'; it must be window, terminal or none",
         cmd_.verb.length());
  if (mode == "none" || s_.plot().empty()) return;
  Target target;
  target.kind = mode == "terminal" ? Output::Terminal : Output::Window;
  const std::string error = s_.gnuplot().render(s_.plot().figure(s_.runs()), target, s_.out());
  if (!error.empty()) fail(cmd_.offset, error, cmd_.verb.length());
}

// The curves named by the arguments, of the latest run: `y` or `y(x)`.
std::vector<Curve> CommandRunner::curves() {
  need_args(1, 1000);
  const Results* r = s_.results();
  if (!r) fail(cmd_.offset, "nothing to plot: no simulation has run yet", cmd_.verb.length());
  std::vector<Curve> out;
  // A reference as the results name their columns: "x" or "x[sys]".
  auto written = [](const ast::Ref& ref) {
    return ref.name.text + (ref.system ? "[" + ref.system->text + "]" : std::string());
  };
  auto stored = [&](size_t i, const std::string& name) {
    if (r->column_of(name) != -1) return;  // a stored variable or the time
    // A variable of the model that was not stored, or no variable at all.
    if (s_.model()) variable(name, "", cmd_.args[i].offset, static_cast<uint32_t>(name.size()));
    fail_arg(i, "'" + name + "' was not stored in the last run; add it to the store list and "
                "simulate again");
  };
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const std::optional<ast::PlotItem> item = parse_arg(i, word(i), parse_plot_item);
    Curve c;
    c.run = r->number;
    c.y = written(item->y);
    if (item->x) {
      c.x = written(*item->x);
      stored(i, *c.x);
    }
    stored(i, c.y);
    out.push_back(c);
  }
  return out;
}

void CommandRunner::plot() {
  std::vector<Curve> c = curves();
  s_.plot().current().curves = std::move(c);
  draw();
}

void CommandRunner::show() {
  std::vector<Curve> c = curves();
  auto& panel = s_.plot().current().curves;
  panel.insert(panel.end(), c.begin(), c.end());
  draw();
}

void CommandRunner::ashow() {
  std::vector<Curve> c = curves();
  PanelState& panel = s_.plot().current();
  panel.curves.insert(panel.curves.end(), c.begin(), c.end());
  panel.xrange.reset();
  panel.yrange.reset();
  draw();
}

void CommandRunner::axes() {
  PanelState& panel = s_.plot().current();
  if (cmd_.args.empty()) {
    panel.xrange.reset();
    panel.yrange.reset();
    draw();
    return;
  }
  std::optional<std::pair<double, double>> x = panel.xrange, y = panel.yrange;
  for (size_t i = 0; i < cmd_.args.size(); i += 3) {
    const std::string which = ast::lower(word(i));
    if (which != "h" && which != "v")
      fail_arg(i, "expected h (horizontal) or v (vertical), then two numbers");
    if (i + 2 >= cmd_.args.size()) fail(cmd_.end, "expected two numbers after " + which);
    const double lo = number(i + 1), hi = number(i + 2);
    if (!(lo < hi)) fail_arg(i + 2, "the upper limit must be above the lower one");
    (which == "h" ? x : y) = std::make_pair(lo, hi);
  }
  panel.xrange = x;
  panel.yrange = y;
  draw();
}

void CommandRunner::split() {
  need_args(2, 3);
  const double rows = number(0), cols = number(1);
  const double select = cmd_.args.size() > 2 ? number(2) : 1;
  auto whole = [](double v, double max) { return v >= 1 && v <= max && v == static_cast<int>(v); };
  if (!whole(rows, 8)) fail_arg(0, "the number of rows must be a whole number from 1 to 8");
  if (!whole(cols, 8)) fail_arg(1, "the number of columns must be a whole number from 1 to 8");
  if (!whole(select, rows * cols))
    fail_arg(2, "the panel must be a whole number from 1 to " + std::to_string(static_cast<int>(rows * cols)));
  s_.plot().split(static_cast<int>(rows), static_cast<int>(cols), static_cast<int>(select));
}

void CommandRunner::text() {
  need_args(0, 1);
  s_.plot().current().title = cmd_.args.empty() ? std::string() : word(0);
  draw();
}

void CommandRunner::hcopy() {
  need_args(1, 1);
  if (s_.plot().empty()) fail(cmd_.offset, "nothing to copy: plot something first", cmd_.verb.length());
  Target target;
  target.kind = Output::File;
  target.path = word(0);
  const fs::path dir = fs::path(target.path).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  const std::string error = s_.gnuplot().render(s_.plot().figure(s_.runs()), target, s_.out());
  if (!error.empty()) fail_arg(0, error);
}

}  // namespace clyde::interp
