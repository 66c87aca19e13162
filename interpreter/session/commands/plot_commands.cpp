// The plotting commands: PLOT, SHOW, ASHOW build the current panel from
// stored variables of the kept runs; AXES, SPLIT, TEXT, LEGEND and MARK
// shape it; HCOPY writes it to a file. The figure is drawn on the screen
// after each change when Clyde runs on a terminal (or as CLYDE_PLOT says).
#include <unistd.h>

#include <algorithm>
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
    if (!r->analysis.empty())  // a linear analysis: its columns are no model variables
      fail_arg(i, "the last run (" + r->analysis + ") has no column '" + name + "'" +
                      did_you_mean(name, r->names) + "; its columns: " + r->time_name + " " +
                      join(r->names, " "));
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

namespace {

// The axis a word names, h or v; x and y get a hint.
std::string axis_hint(const std::string& which) {
  if (which == "x") return " (did you mean 'h'?)";
  if (which == "y") return " (did you mean 'v'?)";
  return "";
}

}  // namespace

void CommandRunner::axes() {
  PanelState& panel = s_.plot().current();
  if (cmd_.args.empty()) {
    panel.xrange.reset();
    panel.yrange.reset();
    draw();
    return;
  }
  PanelState next = panel;
  const auto is_word = [&](size_t i) { return cmd_.args[i].kind == ast::CommandArg::Kind::Word; };
  for (size_t i = 0; i < cmd_.args.size();) {
    const std::string which = is_word(i) ? ast::lower(word(i)) : std::string();
    if (which != "h" && which != "v")
      fail_arg(i, "expected h (horizontal) or v (vertical), then two numbers and/or a 'label'" +
                      axis_hint(which));
    const size_t at = i++;
    bool given = false;
    if (i < cmd_.args.size() && is_word(i) && ast::lower(word(i)) != "h" && ast::lower(word(i)) != "v") {
      if (i + 1 >= cmd_.args.size() || !is_word(i + 1))
        fail(i + 1 < cmd_.args.size() ? cmd_.args[i + 1].offset : cmd_.end,
             "expected a second number after " + which + " " + word(i));
      const double lo = number(i), hi = number(i + 1);
      if (!(lo < hi)) fail_arg(i + 1, "the upper limit must be above the lower one");
      (which == "h" ? next.xrange : next.yrange) = std::make_pair(lo, hi);
      i += 2;
      given = true;
    }
    if (i < cmd_.args.size() && cmd_.args[i].kind == ast::CommandArg::Kind::Quoted) {
      (which == "h" ? next.xlabel : next.ylabel) = word(i);
      ++i;
      given = true;
    }
    if (!given) fail_arg(at, "expected two numbers and/or a quoted label after " + which);
  }
  panel = std::move(next);
  draw();
}

void CommandRunner::legend() {
  need_args(0, 2);
  const std::string places =
      "top left, top right, bottom left, bottom right, outside, below, off or auto";
  static const std::vector<std::string> words = {"top", "bottom", "left", "right", "outside",
                                                 "below", "off", "auto"};
  std::string said;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const std::string w = ast::lower(word(i));
    if (std::find(words.begin(), words.end(), w) == words.end())
      fail_arg(i, "expected " + places + did_you_mean(w, words));
    said += (i ? " " : "") + w;
  }
  // Either order of a corner: "left top" is "top left".
  if (said == "left top" || said == "right top" || said == "left bottom" || said == "right bottom")
    said = said.substr(said.find(' ') + 1) + " " + said.substr(0, said.find(' '));
  static const std::pair<const char*, LegendPlace> table[] = {
      {"", LegendPlace::Auto},           {"auto", LegendPlace::Auto},
      {"top left", LegendPlace::TopLeft}, {"top right", LegendPlace::TopRight},
      {"bottom left", LegendPlace::BottomLeft}, {"bottom right", LegendPlace::BottomRight},
      {"outside", LegendPlace::Outside}, {"below", LegendPlace::Below},
      {"off", LegendPlace::Off}};
  for (const auto& [name, place] : table)
    if (said == name) {
      s_.plot().current().legend = place;
      draw();
      return;
    }
  if (said == "top" || said == "bottom") fail_arg(0, "expected left or right after " + said);
  if (said == "left" || said == "right") fail_arg(0, "expected top or bottom before " + said);
  fail_arg(cmd_.args.size() - 1, "'" + said + "' is no place for the legend: expected " + places);
}

void CommandRunner::mark() {
  PanelState& panel = s_.plot().current();
  if (cmd_.args.empty()) {
    panel.marks.clear();
    draw();
    return;
  }
  need_args(2, 3);
  const std::string which =
      cmd_.args[0].kind == ast::CommandArg::Kind::Word ? ast::lower(word(0)) : std::string();
  if (which != "h" && which != "v")
    fail_arg(0, "expected h (a vertical line at a time or horizontal position) or v (a "
                "horizontal line at a vertical position)" + axis_hint(which));
  Mark m;
  m.across_x = which == "h";
  m.at = number(1);
  if (cmd_.args.size() > 2) {
    if (cmd_.args[2].kind != ast::CommandArg::Kind::Quoted)
      fail_arg(2, "expected the mark's text in quotes");
    m.text = word(2);
  }
  panel.marks.push_back(m);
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
