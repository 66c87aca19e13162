// Runs a model over an interval: sets parameters and initial values, steps
// the integrator from event to event (located zero crossings and discrete
// sampling instants, each followed by a restart), and records the stored
// variables at the communication points.
#pragma once

#include <atomic>
#include <functional>
#include <unordered_map>
#include <vector>

#include "interpreter/solvers/integrator.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/run/results.hpp"
#include "interpreter/run/run_state.hpp"

namespace clyde::interp {

class Simulator {
 public:
  Simulator(const Model& model, SolverSettings settings) : model_(model), settings_(settings) {}

  // `store`: model variables to record. `interrupt`, when set during the
  // run, stops it like a failure ("interrupted") with the results so far.
  Results run(RunState& state, const Overrides& parameters, const Overrides& initial_values,
              const RunRequest& request, const std::vector<int>& store,
              const std::atomic<bool>* interrupt = nullptr);

  // Called with the time reached after every solver return (often: keep it
  // cheap).
  std::function<void(double t)> progress;

 private:
  const Model& model_;
  SolverSettings settings_;
};

}  // namespace clyde::interp
