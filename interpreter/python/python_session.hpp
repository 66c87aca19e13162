// A Clyde session as Python sees it: commands as text in, printed text out,
// a failed command as an exception carrying the same file:line:col message,
// and runs as NumPy views of the stored samples. Independent of pybind11,
// so that what it does is plain C++ (module.cpp only binds it).
#pragma once

#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/session/session.hpp"

namespace clyde::python {

// A command that failed: its diagnostics as the prompt prints them.
struct CommandError {
  std::string message;
};

// A simulation that failed after its first step: the run, kept with its
// samples up to the failure, and why.
struct SimulationFailed {
  std::string message;
  std::shared_ptr<const interp::Results> run;
};

class PythonSession {
 public:
  PythonSession();

  // Runs command lines (several separated by newlines, as a macro file's
  // body), returns what they printed; throws CommandError at the first
  // failure, with what they printed before it kept in the message's head.
  std::string run(const std::string& commands);
  // `par NAME: VALUE` / `init NAME: VALUE` for each pair.
  void par(const std::vector<std::pair<std::string, double>>& values);
  void init(const std::vector<std::pair<std::string, double>>& values);
  // `simu T0 T1 [DT]` (dt <= 0: the default); the run it kept. Throws
  // SimulationFailed when it kept a run that failed, CommandError when it
  // kept none.
  std::shared_ptr<const interp::Results> simu(double t0, double t1, double dt);
  // The latest run (a simulation or an analysis kept as one), or null.
  std::shared_ptr<const interp::Results> latest() const;
  // A new, independent session over a clone of this one's model
  // (interp::Session::clone: what carries over and what does not); throws
  // CommandError when nothing is loaded.
  std::unique_ptr<PythonSession> clone() const;

 private:
  std::ostringstream out_, err_;
  // Held by pointer so that clone() can put a cloned session, printing to
  // the new one's streams, in its place.
  std::unique_ptr<interp::Session> session_;
  // One caller at a time: Python threads that share a session (the GIL is
  // released while it runs) wait for each other instead of racing on it.
  // Recursive, since simu, par and init hold it across the runs they make.
  mutable std::recursive_mutex mutex_;
};

// The column `name` of a run (its time for `t`) as a strided view into
// r.data: {pointer to the first value, stride in doubles}; throws
// CommandError naming the stored columns when there is none.
struct ColumnView {
  const double* first;
  size_t stride;
};
ColumnView column(const interp::Results& r, const std::string& name);

}  // namespace clyde::python
