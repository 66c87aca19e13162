// Many runs of one model, each from its own settings, on a pool of threads:
// each thread runs its runs on its own clone of the model (Model::clone),
// from a fresh run state, so that a run gives bit for bit what the same run
// made alone gives. What to keep of a run is the caller's: `finish` sees
// each run's results on the thread that made it.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "interpreter/compile/model.hpp"
#include "interpreter/run/results.hpp"
#include "interpreter/run/run_state.hpp"

namespace clyde::interp {

// One run: every parameter and initial value it starts from (the settings
// it would have been made with alone).
struct SweepRun {
  Overrides parameters, initial_values;
};

struct SweepPlan {
  RunRequest request;  // not a continuation
  SolverSettings settings;
  std::vector<int> store;
  std::vector<SweepRun> runs;
  unsigned jobs = 0;  // threads; 0: std::thread::hardware_concurrency()
};

// The threads a plan of `runs` runs uses for `jobs` asked: no more than
// the runs, at least one.
unsigned sweep_threads(unsigned jobs, size_t runs);

struct SweepProgress {
  size_t finished = 0, total = 0;
};

// Runs plan.runs; calls finish(index, results) on a worker thread as each
// run ends (for different runs at the same time: it must only touch what
// belongs to `index`), and progress on the calling thread about ten times
// a second. `interrupt`, once set, stops the runs under way (their results
// are not passed to finish) and starts no others. Returns how many runs
// finished.
size_t run_sweep(const Model& model, const SweepPlan& plan,
                 const std::function<void(size_t, Results&&)>& finish,
                 const std::atomic<bool>* interrupt = nullptr,
                 const std::function<void(const SweepProgress&)>& progress = {});

}  // namespace clyde::interp
