// The state a user works in, and the one way to read and change it: the
// loaded systems and the model built from them, parameter and initial-value
// settings, the store list, solver settings, the kept runs, macros and
// macro variables. The command handlers, the REPL and the Python module all
// go through this public interface; nothing reaches inside.
//
// Invariants (kept by every member; a member that throws leaves them, and
// the session, as they were):
// - model() is null exactly when systems() is empty; it was assembled from
//   systems() and is never changed, only replaced by load().
// - parameters() holds only variables the model lets `par` set
//   (ModelVariable::parameter); initial_values() only continuous or discrete
//   states; every value in them is finite.
// - runs() holds at most kKeptRuns runs of the current or an earlier model,
//   oldest first, numbered 1, 2, ... in the order they ran; results() is the
//   latest's. A failed run is kept like a completed one.
// - run_state() is valid only after a run of the current model; load()
//   invalidates it, and last_request() with it.
// - linear() is the latest linearisation; linear_current() holds exactly
//   while the model, parameters() and initial_values() are those it was
//   made for (it keeps that model alive, so its variable indices stay valid).
#pragma once

#include <atomic>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "interpreter/plot/plot_state.hpp"
#include "interpreter/run/results.hpp"
#include "interpreter/run/run_state.hpp"
#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

class Gnuplot;
class Model;
struct LinearAnalysis;  // linear_analysis.hpp
struct Identification;  // interpreter/ident/identification.hpp
struct CheckedSystem;
struct SweepRequest;   // sweep.hpp
struct SweepOutcome;
using ModelPtr = std::shared_ptr<const Model>;
using CheckedSystemPtr = std::shared_ptr<const CheckedSystem>;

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
  // Per formal: the text it stands for when the call leaves it out
  // (`MACRO arm mass3: 0.5`), or none (the call must give it).
  std::vector<std::optional<std::string>> defaults;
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
  static constexpr size_t kKeptRuns = 8;

  Session(std::ostream& out, std::ostream& err);
  ~Session();

  // A new session printing to out/err that holds what this one has loaded
  // and set, ready for runs of its own: a clone of the model (Model::clone:
  // nothing read, parsed or compiled again), the same systems, parameter
  // and initial-value settings, store list, solver settings, macros and
  // LET variables. It starts with no runs (numbered from 1 again), no run
  // state (so `simu cont` needs a run of its own), no linearisation or
  // identification, the default plot settings and no remembered command
  // arguments. Afterwards the two are independent: they may run in
  // different threads at the same time. Throws UserError when nothing is
  // loaded (session_clone.cpp).
  std::unique_ptr<Session> clone(std::ostream& out, std::ostream& err) const;

  // ---- commands ------------------------------------------------------------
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
  void request_stop() { stopped_ = true; }
  // Whether a MACRO typed at the prompt awaits its END (a continuation prompt).
  bool defining_macro() const { return defining_.has_value(); }
  std::vector<std::string> macro_names() const;
  // Set from a signal handler to stop a running simulation or macro.
  std::atomic<bool>& interrupt_flag() { return interrupt_; }
  // Whether a simulation is running (so that an interrupt has one to stop).
  bool simulating() const { return simulating_; }
  std::ostream& out() { return out_; }

  // ---- systems -------------------------------------------------------------
  const std::vector<CheckedSystemPtr>& systems() const { return systems_; }
  const ModelPtr& model() const { return model_; }
  // Makes `systems` the loaded model (throws UserError if they do not
  // assemble). With keep_settings, the parameter and initial-value settings
  // of variables still there (same system and name) are kept.
  void load(std::vector<CheckedSystemPtr> systems, bool keep_settings);

  // ---- settings ------------------------------------------------------------
  const Overrides& parameters() const { return parameters_; }
  const Overrides& initial_values() const { return initial_values_; }
  // Throw UserError (without a place; the caller adds it) for a variable of
  // the wrong role or a non-finite value.
  void set_parameter(int var, double value);
  // Why a native block's parameter cannot take `value` (its declared
  // range), as "beam: E must be > 0, not -1"; nothing when it can.
  std::optional<std::string> parameter_problem(int var, double value) const;
  void set_initial_value(int var, double value);
  // Puts back settings taken earlier from parameters() / initial_values().
  void restore_settings(Overrides parameters, Overrides initial_values);
  // What `par` / `init` would use for a parameter or state: its setting, or
  // the system's default.
  double setting(int var) const;
  // The value of a model variable now: a parameter's setting; after a run,
  // its value at the end of the run (time: the time reached); before one, a
  // state's setting. Null when it has none yet (a computed variable before
  // any run).
  std::optional<double> current_value(int var) const;
  // The time reached by the last run, whether or not a system declares TIME
  // (`t` in commands); null before any run.
  std::optional<double> current_time() const;
  // Whether a command's name (lower case, no system) is the time: `t` when no
  // variable of the model is named so.
  bool names_time(std::string_view key) const;
  // After a run whose final values are not all finite: notes on the first
  // statements that are not, with the operation that made each value.
  std::vector<Diagnostic> why_not_finite() const;

  // The store list as typed (names are re-resolved against each new model).
  const std::vector<std::string>& store_names() const { return store_; }
  void set_store_names(std::vector<std::string> names) { store_ = std::move(names); }

  const SolverSettings& settings() const { return settings_; }
  void set_settings(const SolverSettings& s) { settings_ = s; }

  // ---- runs ----------------------------------------------------------------
  const RunState& run_state() const { return run_state_; }
  // The last run that did not continue another (what `simu` alone repeats).
  const std::optional<RunRequest>& last_request() const { return last_run_; }
  // Runs the model (there must be one) from the settings, recording
  // `store`, and returns the results. The run is kept (and becomes the
  // latest) when it made at least one step, also when it then failed (its
  // Results::failure says why); a run refused before its first step is not
  // kept, so the last good run stays the latest. `progress` is called with
  // the time reached.
  std::shared_ptr<const Results> simulate(const RunRequest& request, const std::vector<int>& store,
                                          const std::function<void(double)>& progress = {});
  // Keeps the results of an analysis (bode, step, impulse) as the latest
  // run: numbered, labelled with the model and the settings as a
  // simulation is, so that plot, export and disp runs see it.
  std::shared_ptr<const Results> keep(Results r);
  // Runs the model once a point of `request` (there must be a model), on
  // request.jobs threads, each point from the present settings with the
  // point's values over them, and keeps the table of outputs as the latest
  // run, after the points' runs when request.keep_runs (those that made a
  // step, in grid order). The settings, run_state() and last_request() stay
  // as they were. An interrupt stops it, keeping the points that finished.
  // `progress` is called with the points finished and their total.
  SweepOutcome sweep(const SweepRequest& request,
                     const std::function<void(size_t, size_t)>& progress = {});
  const Results* results() const { return runs_.empty() ? nullptr : runs_.back().results.get(); }
  const std::deque<StoredRun>& runs() const { return runs_; }

  // ---- linear analysis -----------------------------------------------------
  // The latest linearisation (linearize, or one made on demand), null
  // before any; current() tells whether it was made for the present model
  // and settings.
  const std::shared_ptr<const LinearAnalysis>& linear() const { return linear_; }
  bool linear_current() const {
    return linear_ && linear_model_ == model_ && linear_parameters_ == parameters_ &&
           linear_initial_values_ == initial_values_;
  }
  void set_linear(std::shared_ptr<const LinearAnalysis> a) {
    linear_ = std::move(a);
    linear_model_ = model_;
    linear_parameters_ = parameters_;
    linear_initial_values_ = initial_values_;
  }

  // ---- identification ------------------------------------------------------
  // The latest `ident` estimates (null before any), for later steps to use.
  const std::shared_ptr<const Identification>& identification() const { return identification_; }
  void set_identification(std::shared_ptr<const Identification> i) { identification_ = std::move(i); }

  // ---- macros --------------------------------------------------------------
  // The text given for a formal of the running macro, if `key` is one.
  const std::string* macro_argument(const std::string& key) const;
  // LET and FOR variables, by lower-case name.
  std::optional<double> macro_variable(const std::string& key) const;
  void set_macro_variable(const std::string& key, double value) { variables_[key] = value; }
  // Where names of files are looked for: the current directory, the running
  // macro's directory, then CLYDE_PATH.
  std::vector<std::filesystem::path> search_path() const;
  // The value of a name in a command's expression: a macro argument, a
  // macro variable (LET, FOR), or a model variable's current value.
  std::optional<double> name_value(const ast::Ref& ref, const SourcePtr& src, Diagnostics& diags);

  // The arguments a command last ran with (after macro substitution), for
  // the commands that repeat them when given none.
  const std::string* last_arguments(std::string_view verb) const;
  void remember_arguments(std::string_view verb, std::string words) { last_args_[std::string(verb)] = std::move(words); }

  // ---- plotting ------------------------------------------------------------
  PlotState& plot() { return plot_; }
  Gnuplot& gnuplot();  // started on first use

 private:
  class BodyRun;  // control_flow.cpp

  // The command-file machinery (control_flow.cpp, macros.cpp).
  bool execute_all(const std::shared_ptr<const ast::CommandFile>& file, bool keep_going);
  // Runs a macro body or command file with the macro control flow (LABEL,
  // GOTO, IF ... GOTO, FOR ... NEXT). Without keep_going the first error is
  // thrown; with it each error is reported and the next command runs.
  bool run_body(const std::vector<CommandRef>& body, bool keep_going);
  // Runs one command; throws UserError.
  void execute(const CommandRef& ref);
  void call_macro(const Macro& macro, const CommandRef& call);
  // A macro call's argument i with its `$name` templates filled in where the
  // call stands (in the callee the names would be the callee's).
  std::string call_argument(const CommandRef& call, size_t i, const std::string& text);
  const Macro* find_macro(const std::string& key, const CommandRef& call);
  bool load_command_file(const std::filesystem::path& path, bool keep_going);
  // name_value seen from macro level `level` (frames_[level - 1] is the
  // running macro; 0: outside every macro). A macro argument's text is
  // evaluated one level down, where the caller wrote it, so `inner a`
  // called with its own formal's name means the caller's `a`.
  std::optional<double> name_value_at(size_t level, const ast::Ref& ref, const SourcePtr& src,
                                      Diagnostics& diags);
  void report(const Diagnostics& diags);
  // keep() with the settings the run was made with.
  std::shared_ptr<const Results> keep(Results r, const Overrides& parameters,
                                      const Overrides& initial_values);

  std::ostream& out_;
  std::ostream& err_;

  std::vector<CheckedSystemPtr> systems_;
  ModelPtr model_;
  Overrides parameters_;      // model variable -> value set by `par`
  Overrides initial_values_;  // model variable -> value set by `init`
  std::vector<std::string> store_;
  SolverSettings settings_;
  std::optional<RunRequest> last_run_;
  std::deque<StoredRun> runs_;
  std::shared_ptr<const LinearAnalysis> linear_;
  ModelPtr linear_model_;  // what linear_ was made for
  Overrides linear_parameters_, linear_initial_values_;
  std::shared_ptr<const Identification> identification_;
  int run_count_ = 0;
  RunState run_state_;
  PlotState plot_;
  std::unique_ptr<Gnuplot> gnuplot_;
  std::map<std::string, Macro> macros_;
  std::map<std::string, double> variables_;
  std::map<std::string, std::string> last_args_;
  std::vector<Frame> frames_;
  std::optional<Macro> defining_;  // a macro definition being read (MACRO ... END)
  bool stopped_ = false;
  std::atomic<bool> interrupt_{false};
  std::atomic<bool> simulating_{false};
  // For the length of a run or a sweep: simulating() true, and an interrupt
  // from before it forgotten.
  class Simulating {
   public:
    explicit Simulating(Session& s) : s_(s) {
      s_.interrupt_ = false;
      s_.simulating_ = true;
    }
    ~Simulating() { s_.simulating_ = false; }
    Simulating(const Simulating&) = delete;
    Simulating& operator=(const Simulating&) = delete;

   private:
    Session& s_;
  };
};

}  // namespace clyde::interp
