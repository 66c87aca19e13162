// A progress bar on stderr for runs that take longer than half a second on
// a terminal: simulated time reached, wall time, and an estimate of the rest.
// Silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace clyde::interp {

class ProgressBar {
 public:
  ProgressBar(double t0, double t1);
  ~ProgressBar();  // clears the bar
  void update(double t);

 private:
  double t0_, t1_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace clyde::interp
