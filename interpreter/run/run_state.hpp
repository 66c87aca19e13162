// What a run starts from and leaves behind, as plain data: the request,
// the parameter and initial-value settings, and the final state that
// `simu cont` goes on from. Kept apart from the simulator so that holders of
// a session need not see the model or the solvers.
#pragma once

#include <unordered_map>
#include <vector>

namespace clyde::interp {

// What a run leaves behind, so that `simu cont` can go on from it and
// `disp` can show final values.
struct RunState {
  std::vector<double> slots;
  std::vector<double> modes;
  std::vector<double> next_sample;  // per discrete system, then per sampled block
  double t = 0;
  bool valid = false;
};

// Model variable index -> value, for parameters and initial values.
using Overrides = std::unordered_map<int, double>;

struct RunRequest {
  double t0 = 0, t1 = 1;
  double dt = 0;          // communication (store) interval; 0: (t1 - t0) / 1000
  bool resume = false;    // continue from RunState (t0 is then its time)
};

}  // namespace clyde::interp
