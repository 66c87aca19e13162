// The stored outcome of one simulation: the recorded variables at every
// communication point, the solver's statistics, the events located and, for
// a failed run, why it stopped (the data up to the failure is kept).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "interpreter/solvers/integrator.hpp"
// format_number, which the users of results print them with.
#include "interpreter/text/number_format.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

struct EventRecord {
  double time = 0;
  std::string what;  // "x < 1 in dx[proc] (proc.t:7) became false", "sample of pi"
};

struct Results {
  std::vector<int> variables;     // model variable indices, one per column
  std::vector<std::string> names; // column headers (time excluded)
  std::string time_name = "t";     // the time column's header
  // Other names of the time column: the systems' TIME variables.
  std::vector<std::string> time_aliases;
  std::vector<double> time;
  std::vector<double> data;       // row-major: time.size() rows x names.size()
  // A linear analysis stored as a run (bode, step, impulse): what it is
  // ("bode of y <- u, ..."), shown by `disp runs` instead of the solver; ""
  // for a simulation. Its independent variable is `time` under time_name
  // (omega for a Bode run), drawn on a log axis when log_x.
  std::string analysis;
  bool log_x = false;
  // Drawn as points, not joined (a pole-zero map).
  bool points = false;

  int number = 0;                    // the run's number in the session (1, 2, ...)
  std::vector<std::string> systems;  // the model: "ThreeLinkSys", "left=arm"
  std::vector<std::string> changed;  // "m3 = 0.001": parameters and initial values set
  SolverSettings settings;
  SolverStats stats;
  long rhs_calls = 0;          // model right-hand-side evaluations
  double wall_seconds = 0;
  double t_start = 0, t_end = 0, t_reached = 0;
  std::vector<EventRecord> events;
  // Set when the run stopped early: the message and notes pointing at the
  // statements that went bad.
  std::optional<Diagnostic> failure;
  // The failure is an interruption (Ctrl-C), not something that went wrong.
  bool interrupted = false;

  size_t rows() const { return time.size(); }
  size_t columns() const { return names.size(); }
  double at(size_t row, size_t column) const { return data[row * names.size() + column]; }
  // What column_of returns for the time, which every run stores.
  static constexpr int kTimeColumn = -2;
  // A stored variable's column (case-insensitive); kTimeColumn for `t`
  // (unless a variable is named t) or a TIME variable's name; -1 if absent.
  int column_of(std::string_view name) const;
  // The value at `row` of a column_of() result (the time for kTimeColumn).
  double value(size_t row, int column) const {
    return column == kTimeColumn ? time[row] : at(row, static_cast<size_t>(column));
  }
  const std::string& column_name(int column) const {
    return column == kTimeColumn ? time_name : names[static_cast<size_t>(column)];
  }
};

// CSV: a header row "t,x,y" then one row per point, '.' decimals and 17
// significant digits. `columns` selects and orders the columns (all if empty).
void write_csv(std::ostream& out, const Results& r, const std::vector<int>& columns);
// SIMNON's layout: a line `" t x y` then whitespace-separated numbers.
void write_simnon(std::ostream& out, const Results& r, const std::vector<int>& columns);

}  // namespace clyde::interp
