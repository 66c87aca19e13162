// SWEEP: runs of the model over a grid of parameter or initial values, or a
// list of points from a CSV file, on every core; a table of the outputs.
//   sweep AXIS ... -> OUTPUT ... [simu T0 T1 [DT]] [jobs N]
//   AXIS: NAME FROM TO COUNT  |  file FILE.csv (its header names the columns)
#include <algorithm>
#include <cmath>
#include <fstream>

#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/progress_bar.hpp"
#include "interpreter/session/sweep.hpp"
#include "lang/number_table.hpp"

namespace clyde::interp {

namespace {

// More points than this is surely a slip (10 million runs of the smallest
// model take hours and the table alone gigabytes).
constexpr size_t kMaxPoints = 10'000'000;

// One axis of the grid: its variables and its points (each a value per variable).
struct Axis {
  std::vector<int> variables;
  std::vector<std::vector<double>> points;
};

bool is_word(const ast::CommandArg& a, std::string_view w) {
  return a.kind == ast::CommandArg::Kind::Word && ast::lower(a.text) == w;
}

}  // namespace

void CommandRunner::sweep() {
  const Model& m = model();
  const size_t n_args = cmd_.args.size();
  std::vector<Axis> axes;
  std::vector<int> swept;
  auto add_variable = [&](Axis& axis, int v, auto&& complain) {
    const ModelVariable& mv = m.variables()[v];
    if (!mv.settable_by_par() && !mv.is_state())
      complain("'" + m.display_name(v) + "' is neither a parameter nor a state; a sweep sets parameters, "
               "free inputs and initial values");
    if (std::find(swept.begin(), swept.end(), v) != swept.end())
      complain("'" + m.display_name(v) + "' is swept twice");
    swept.push_back(v);
    axis.variables.push_back(v);
  };

  if (std::none_of(cmd_.args.begin(), cmd_.args.end(), [](const ast::CommandArg& a) { return is_word(a, "->"); }))
    fail(cmd_.end, "expected '->' and the outputs to tabulate after the swept values");
  // The axes, up to `->`.
  size_t i = 0;
  for (; i < n_args && !is_word(cmd_.args[i], "->"); ) {
    Axis axis;
    if (is_word(cmd_.args[i], "file")) {
      if (i + 1 >= n_args) fail(cmd_.args[i].end, "expected a CSV file after 'file'");
      const std::filesystem::path path = find_file(word(i + 1), "data file", cmd_.args[i + 1].offset);
      std::string why;
      SourcePtr src = read_source_file(path.string(), why);
      if (!src) fail_arg(i + 1, why);
      Diagnostics diags;
      std::optional<NumberTable> table = parse_number_table(src, diags);
      if (!table) throw UserError{diags};
      for (size_t c = 0; c < table->names.size(); ++c) {
        const uint32_t at = table->name_offsets[c];
        const auto len = static_cast<uint32_t>(table->names[c].size());
        auto complain = [&](const std::string& message) {
          Diagnostics d;
          d.error(src, at, message, len);
          throw UserError{d};
        };
        const std::optional<ast::Ref> ref = parse_reference(src, at, at + len, diags);
        if (!ref) throw UserError{diags};
        std::vector<int> found;
        if (ref->system) {
          const int s = m.find_system(ref->system->key);
          if (s < 0) complain("no system named '" + ref->system->text + "' in the model");
          if (const int v = m.find_variable(ref->name.key, s); v >= 0) found.push_back(v);
        } else {
          found = m.resolve_name(ref->name.key);
        }
        if (found.empty()) complain("no variable named '" + table->names[c] + "' in the model");
        if (found.size() > 1)
          complain("'" + table->names[c] + "' names several variables (" + m.qualified_name(found[0]) +
                   ", " + m.qualified_name(found[1]) + "); write NAME[SYSTEM]");
        add_variable(axis, found[0], complain);
      }
      axis.points = std::move(table->rows);
      for (const std::vector<double>& row : axis.points)
        for (double x : row)
          if (!std::isfinite(x)) fail_arg(i + 1, "the file holds a value that is not finite");
      i += 2;
    } else {
      if (i + 4 > n_args || is_word(cmd_.args[i + 1], "->") || is_word(cmd_.args[i + 2], "->") ||
          is_word(cmd_.args[i + 3], "->"))
        fail_arg(i, "expected NAME FROM TO COUNT (or file FILE.csv) for each swept variable");
      add_variable(axis, variable(i), [&](const std::string& message) { fail_arg(i, message); });
      const double from = number(i + 1), to = number(i + 2), count = number(i + 3);
      if (!std::isfinite(from)) fail_arg(i + 1, "the first value must be finite");
      if (!std::isfinite(to)) fail_arg(i + 2, "the last value must be finite");
      if (!(count >= 1) || count != std::floor(count) || count > static_cast<double>(kMaxPoints))
        fail_arg(i + 3, "the count of values must be a whole number from 1 to 10 million, not " +
                            format_number(count));
      const auto n = static_cast<size_t>(count);
      if (n == 1 && from != to) fail_arg(i + 3, "one value cannot run from " + format_number(from) +
                                                    " to " + format_number(to) + "; give a count of 2 or more");
      // from + k (to - from) / (n - 1), the last exactly `to`.
      for (size_t k = 0; k < n; ++k)
        axis.points.push_back({k + 1 == n ? to
                                          : from + static_cast<double>(k) * (to - from) /
                                                       static_cast<double>(std::max<size_t>(1, n - 1))});
      i += 4;
    }
    axes.push_back(std::move(axis));
  }
  if (axes.empty())
    fail(i < n_args ? cmd_.args[i].offset : cmd_.end,
         "expected what to sweep: NAME FROM TO COUNT or file FILE.csv, then -> OUTPUT ...");
  ++i;  // the `->`

  SweepRequest req;
  for (; i < n_args && !is_word(cmd_.args[i], "simu") && !is_word(cmd_.args[i], "jobs"); ++i) {
    const int v = variable(i);
    if (m.variables()[v].kind == VarKind::Time) fail_arg(i, "the time is no output to tabulate");
    if (std::find(req.outputs.begin(), req.outputs.end(), v) == req.outputs.end()) req.outputs.push_back(v);
  }
  if (req.outputs.empty()) fail(i < n_args ? cmd_.args[i].offset : cmd_.end, "expected an output after '->'");

  // The options: the interval and the threads.
  bool interval = false;
  while (i < n_args) {
    if (is_word(cmd_.args[i], "simu") && !interval) {
      if (i + 2 >= n_args) fail(cmd_.args[i].end, "expected T0 T1 [DT] after 'simu'");
      req.run.t0 = number(i + 1);
      req.run.t1 = number(i + 2);
      if (!std::isfinite(req.run.t0) || !std::isfinite(req.run.t1) || !(req.run.t1 > req.run.t0))
        fail_arg(i + 2, "the interval must run from a finite T0 to a later finite T1");
      i += 3;
      if (i < n_args && !is_word(cmd_.args[i], "jobs") && cmd_.args[i].kind == ast::CommandArg::Kind::Word) {
        req.run.dt = number(i);
        if (!(req.run.dt > 0) || !std::isfinite(req.run.dt)) fail_arg(i, "the store interval must be positive");
        if ((req.run.t1 - req.run.t0) / req.run.dt > 5e7) fail_arg(i, "more than 50 million store points");
        ++i;
      }
      interval = true;
    } else if (is_word(cmd_.args[i], "jobs") && req.jobs == 0) {
      if (i + 1 >= n_args) fail(cmd_.args[i].end, "expected the number of threads after 'jobs'");
      const double jobs = number(i + 1);
      if (!(jobs >= 1) || jobs != std::floor(jobs) || jobs > 1024)
        fail_arg(i + 1, "the number of threads must be a whole number from 1 to 1024, not " + format_number(jobs));
      req.jobs = static_cast<unsigned>(jobs);
      i += 2;
    } else {
      fail_arg(i, "unexpected argument (after the outputs: simu T0 T1 [DT], jobs N)");
    }
  }
  if (!interval) {
    if (!s_.last_request())
      fail(cmd_.offset, "no interval to run over: run 'simu T0 T1' first, or end the sweep with "
                        "'simu T0 T1 [DT]'", cmd_.verb.length());
    req.run = *s_.last_request();
  }

  // The grid: the first axis varies slowest, as nested FOR loops written in order.
  size_t total = 1;
  for (const Axis& a : axes) {
    if (total > kMaxPoints / a.points.size())
      fail(cmd_.offset, "more than 10 million points to run", cmd_.verb.length());
    total *= a.points.size();
  }
  for (const Axis& a : axes) req.variables.insert(req.variables.end(), a.variables.begin(), a.variables.end());
  req.points.reserve(total);
  for (size_t p = 0; p < total; ++p) {
    std::vector<double> point;
    size_t rest = p;
    std::vector<size_t> index(axes.size());
    for (size_t a = axes.size(); a-- > 0;) {
      index[a] = rest % axes[a].points.size();
      rest /= axes[a].points.size();
    }
    for (size_t a = 0; a < axes.size(); ++a)
      point.insert(point.end(), axes[a].points[index[a]].begin(), axes[a].points[index[a]].end());
    req.points.push_back(std::move(point));
  }
  // Whole runs while they fit, with the table, in the runs the session keeps.
  req.keep_runs = total < Session::kKeptRuns;
  if (req.keep_runs) req.store = store_list();

  SweepOutcome out;
  {
    ProgressBar bar(0, static_cast<double>(total), "runs");
    out = s_.sweep(req, [&](size_t done, size_t) { bar.update(static_cast<double>(done)); });
  }
  auto describe = [&](size_t p) {
    std::string s;
    for (size_t k = 0; k < req.variables.size(); ++k)
      s += (k ? ", " : "") + m.display_name(req.variables[k]) + " = " +
           format_number(req.points[p][k], kShownDigits);
    return s;
  };
  for (const SweepFailure& f : out.failures)
    s_.out() << "sweep: point " << f.point + 1 << " (" << describe(f.point) << ") failed: " << f.why.message
             << '\n';
  const Results& t = *out.table;
  std::string columns = t.time_name;
  for (const std::string& name : t.names) columns += " " + name;
  if (out.interrupted)
    s_.out() << "sweep: interrupted; the " << out.finished << " of " << total
             << " points that finished are kept";
  else
    s_.out() << "sweep: " << total << (total == 1 ? " point" : " points") << " on " << out.threads
             << (out.threads == 1 ? " thread" : " threads");
  if (!out.run_numbers.empty())
    s_.out() << "; runs " << out.run_numbers.front() << " to " << out.run_numbers.back();
  s_.out() << "; table: run " << t.number << " (" << columns << ")\n";
}

}  // namespace clyde::interp
