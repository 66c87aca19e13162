// Session::sweep: the points' settings, the runs on the thread pool, and
// what is kept of them (the table, and the runs themselves when asked).
#include "interpreter/session/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "interpreter/compile/model.hpp"
#include "interpreter/run/sweep.hpp"
#include "interpreter/session/session.hpp"

namespace clyde::interp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A point's row of the table: its values, then per output its final value,
// minimum and maximum over the stored points (NaN for a run that failed).
std::vector<double> summary_row(const std::vector<double>& point, const Results& r,
                                const std::vector<int>& outputs) {
  std::vector<double> row = point;
  for (int v : outputs) {
    const auto col = std::find(r.variables.begin(), r.variables.end(), v) - r.variables.begin();
    if (r.failure || r.rows() == 0) {
      row.insert(row.end(), {kNaN, kNaN, kNaN});
      continue;
    }
    double lo = r.at(0, static_cast<size_t>(col)), hi = lo;
    for (size_t i = 1; i < r.rows(); ++i) {
      const double x = r.at(i, static_cast<size_t>(col));
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    row.insert(row.end(), {r.at(r.rows() - 1, static_cast<size_t>(col)), lo, hi});
  }
  return row;
}

}  // namespace

SweepOutcome Session::sweep(const SweepRequest& request,
                            const std::function<void(size_t, size_t)>& progress) {
  const Model& m = *model_;
  SweepPlan plan;
  plan.request = request.run;
  plan.request.resume = false;
  plan.settings = settings_;
  plan.jobs = request.jobs;
  // Every point starts from the session's settings with its own values over them.
  for (const std::vector<double>& point : request.points) {
    SweepRun run{parameters_, initial_values_};
    for (size_t k = 0; k < request.variables.size(); ++k) {
      const int var = request.variables[k];
      (m.variables()[var].settable_by_par() ? run.parameters : run.initial_values)[var] = point[k];
    }
    plan.runs.push_back(std::move(run));
  }
  // What the store list records, with the outputs added, when the runs are
  // kept whole; otherwise just the outputs.
  if (request.keep_runs) plan.store = request.store;
  for (int v : request.outputs)
    if (std::find(plan.store.begin(), plan.store.end(), v) == plan.store.end()) plan.store.push_back(v);

  const size_t n = request.points.size();
  std::vector<std::optional<std::vector<double>>> rows(n);
  std::vector<std::optional<Results>> whole(n);
  std::vector<std::optional<Diagnostic>> failure(n);
  const Simulating simulating(*this);
  SweepOutcome out;
  out.threads = sweep_threads(request.jobs, n);
  out.finished = run_sweep(
      m, plan,
      [&](size_t i, Results&& r) {
        rows[i] = summary_row(request.points[i], r, request.outputs);
        if (r.failure) failure[i] = r.failure;
        if (request.keep_runs) whole[i] = std::move(r);
      },
      &interrupt_,
      [&](const SweepProgress& p) {
        if (progress) progress(p.finished, p.total);
      });
  out.interrupted = interrupt_.load();

  for (size_t i = 0; i < n; ++i) {
    if (failure[i]) out.failures.push_back({i, *failure[i]});
    // As simu: a run refused before its first step is not kept.
    if (whole[i] && !(whole[i]->failure && whole[i]->rows() <= 1 && whole[i]->stats.steps == 0))
      out.run_numbers.push_back(
          keep(std::move(*whole[i]), plan.runs[i].parameters, plan.runs[i].initial_values)->number);
  }

  Results table;
  std::string swept;
  for (int v : request.variables) swept += (swept.empty() ? "" : ", ") + m.display_name(v);
  table.analysis = "sweep of " + swept + ": " + std::to_string(n) + (n == 1 ? " point, " : " points, ") +
                   format_number(plan.request.t0) + " to " + format_number(plan.request.t1);
  table.time_name = "point";
  // Its columns are named, not model variables' samples (as an analysis's).
  for (int v : request.variables) {
    table.variables.push_back(-1);
    table.names.push_back(m.display_name(v));
  }
  for (int v : request.outputs)
    for (std::string& name : sweep_columns(m.display_name(v))) {
      table.variables.push_back(-1);
      table.names.push_back(std::move(name));
    }
  for (size_t i = 0; i < n; ++i)
    if (rows[i]) {
      table.time.push_back(static_cast<double>(i + 1));
      table.data.insert(table.data.end(), rows[i]->begin(), rows[i]->end());
    }
  table.settings = settings_;
  table.t_start = plan.request.t0;
  table.t_end = table.t_reached = plan.request.t1;
  out.table = keep(std::move(table));
  return out;
}

}  // namespace clyde::interp
