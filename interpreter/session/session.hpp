// The state a user works in: loaded systems and the model built from them,
// parameter and initial-value settings, the store list, solver settings, the
// last results, and the macros defined so far. Commands read and change it;
// a failed command leaves it as it was.
#pragma once

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/solvers/integrator.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/plot/plot_state.hpp"
#include "interpreter/run/results.hpp"
#include "interpreter/run/simulator.hpp"
#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

// One command of a parsed command file.
struct CommandRef {
  std::shared_ptr<const ast::CommandFile> file;
  size_t index = 0;
  const ast::Command& command() const { return file->commands[index]; }
};

// A macro: `MACRO name formal ...` up to `END` in a command file or typed.
struct Macro {
  std::string name;
  std::vector<std::string> formals;  // lower-case keys
  std::vector<CommandRef> body;
  CommandRef header;                 // the MACRO command
  std::filesystem::path directory;   // where it was defined
};

// One level of macro execution: the actual arguments of the formals.
struct Frame {
  const Macro* macro = nullptr;
  std::map<std::string, std::string> arguments;  // formal key -> actual text
  std::filesystem::path directory;
};

class Session {
 public:
  Session(std::ostream& out, std::ostream& err);
  ~Session();

  // Runs a command file given on the command line: plain commands, or macro
  // definitions (then the macro named like the file, or the only one, runs).
  // Stops at the first error; returns false after reporting it.
  bool run_script(const std::string& path);
  // Runs the commands of `source` in order; with keep_going, an error is
  // reported and the next command runs (stdin, the REPL).
  bool run_commands(const SourcePtr& source, bool keep_going);
  // One command line typed or given with -e.
  bool run_line(const std::string& text, const std::string& origin, int line);

  bool stopped() const { return stopped_; }
  // Whether a MACRO typed at the prompt awaits its END (a continuation prompt).
  bool defining_macro() const { return defining_.has_value(); }
  std::vector<std::string> macro_names() const;
  // Set from a signal handler to stop a running simulation.
  std::atomic<bool>& interrupt_flag() { return interrupt_; }
  // Whether a simulation is running (so that an interrupt has one to stop).
  bool simulating() const { return simulating_; }

  // ---- used by the command handlers -------------------------------------
  std::ostream& out() { return out_; }
  const ModelPtr& model() const { return model_; }
  const Results* results() const { return runs_.empty() ? nullptr : runs_.back().results.get(); }
  const std::deque<StoredRun>& runs() const { return runs_; }
  const RunState& run_state() const { return run_state_; }
  const Overrides& parameters() const { return parameters_; }
  const Overrides& initial_values() const { return initial_values_; }
  const SolverSettings& settings() const { return settings_; }

 private:
  friend class CommandRunner;

  // Runs commands in order; returns false if any failed (reported). Without
  // keep_going it stops at the first failure.
  bool execute_all(const std::shared_ptr<const ast::CommandFile>& file, bool keep_going);
  // Runs a macro body or command file with the macro control flow (LABEL,
  // GOTO, IF ... GOTO, FOR ... NEXT). Without keep_going the first error is
  // thrown; with it each error is reported and the next command runs.
  bool run_body(const std::vector<CommandRef>& body, bool keep_going);
  // The value of a name in a command's expression: a macro argument, a
  // macro variable (LET, FOR), or a model variable's current value.
  std::optional<double> name_value(const ast::Ref& ref, const SourcePtr& src, Diagnostics& diags);
  // Runs one command; throws UserError.
  void execute(const CommandRef& ref);
  void call_macro(const Macro& macro, const CommandRef& call);
  const Macro* find_macro(const std::string& key, const CommandRef& call);
  bool load_command_file(const std::filesystem::path& path, bool keep_going);
  std::vector<std::filesystem::path> search_path() const;
  void report(const Diagnostics& diags);

  std::ostream& out_;
  std::ostream& err_;

  std::vector<CheckedSystemPtr> systems_;
  ModelPtr model_;
  Overrides parameters_;      // model variable -> value set by `par`
  Overrides initial_values_;  // model variable -> value set by `init`
  std::vector<std::string> store_;  // names as typed (re-resolved after `syst`)
  SolverSettings settings_;
  std::optional<RunRequest> last_run_;
  std::deque<StoredRun> runs_;  // the last kKeptRuns runs, oldest first
  int run_count_ = 0;
  static constexpr size_t kKeptRuns = 8;
  PlotState plot_;
  std::unique_ptr<Gnuplot> gnuplot_;  // started on the first plot
  RunState run_state_;
  std::map<std::string, Macro> macros_;
  std::map<std::string, double> variables_;  // LET and FOR, by lower-case name
  std::vector<Frame> frames_;
  // A macro definition being read (between MACRO and END).
  std::optional<Macro> defining_;
  bool stopped_ = false;
  std::atomic<bool> interrupt_{false};
  std::atomic<bool> simulating_{false};
};

}  // namespace clyde::interp
