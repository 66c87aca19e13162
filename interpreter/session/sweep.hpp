// What a session's sweep is asked and what it leaves: the points of a grid
// or list (values of parameters and initial values), the interval, the
// outputs summarised, and the outcome: the table run (one row a point: the
// point's values, then each output's final value, minimum and maximum at
// the store points), the runs kept whole when they are few, and the
// points that failed. Session::sweep (sweep.cpp) runs it on the run
// room's thread pool (run/sweep.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/run/results.hpp"
#include "interpreter/run/run_state.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

struct SweepRequest {
  std::vector<int> variables;               // swept: parameters, free inputs or states
  std::vector<std::vector<double>> points;  // per point, one value per variable
  RunRequest run;
  std::vector<int> outputs;                 // model variables summarised in the table
  unsigned jobs = 0;                        // 0: every core
  // Whether to keep each run whole (as simu does), with what the store list
  // records; otherwise only the outputs are recorded and summarised.
  bool keep_runs = false;
  std::vector<int> store;  // what a run kept whole records (the outputs are added)
};

struct SweepFailure {
  size_t point = 0;  // index into SweepRequest::points
  Diagnostic why;    // the run's failure
};

struct SweepOutcome {
  std::shared_ptr<const Results> table;  // kept as the latest run
  std::vector<int> run_numbers;          // the runs kept whole, in grid order
  size_t finished = 0;                   // points run to their end (or their failure)
  std::vector<SweepFailure> failures;    // in grid order
  bool interrupted = false;
  unsigned threads = 1;
};

// The table's columns for output `name`: its final value, minimum and maximum
// (distinct from a swept variable's column, which has its bare name).
inline std::vector<std::string> sweep_columns(const std::string& name) {
  return {name + "_end", name + "_min", name + "_max"};
}

}  // namespace clyde::interp
