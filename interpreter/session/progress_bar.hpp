// A progress bar on stderr for runs that take longer than half a second on
// a terminal: simulated time reached (or, for a sweep, the runs finished),
// wall time, and an estimate of the rest.
// Silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace clyde::interp {

class ProgressBar {
 public:
  // `what` names the quantity going from t0 to t1.
  ProgressBar(double t0, double t1, const char* what = "t");
  ~ProgressBar();  // clears the bar
  void update(double t);

 private:
  double t0_, t1_;
  const char* what_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace clyde::interp
