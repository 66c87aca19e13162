#include "interpreter/session/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "interpreter/ops/const_eval.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/run/non_finite.hpp"
#include "interpreter/run/simulator.hpp"
#include "interpreter/system/parameter_range.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& message) {
  UserError e;
  e.diagnostics.error(nullptr, 0, message);
  throw e;
}

}  // namespace

Session::Session(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}
Session::~Session() = default;

void Session::report(const Diagnostics& diags) { print(err_, diags); }

Gnuplot& Session::gnuplot() {
  if (!gnuplot_) gnuplot_ = std::make_unique<Gnuplot>();
  return *gnuplot_;
}

// ---- systems ---------------------------------------------------------------

void Session::load(std::vector<CheckedSystemPtr> systems, bool keep_settings) {
  Diagnostics diags;
  ModelPtr model = Model::assemble(systems, diags);
  diags.sort_by_place();
  if (!model) throw UserError{diags};
  Overrides params, inits;
  if (keep_settings && model_) {
    for (auto [from, to] : {std::pair{&parameters_, &params}, std::pair{&initial_values_, &inits}})
      for (const auto& [var, value] : *from) {
        const ModelVariable& old = model_->variables()[var];
        const int sys = model->find_system(model_->systems()[old.system]->key);
        const int v = model->find_variable(old.key, sys);
        if (v >= 0) (*to)[v] = value;
      }
  }
  systems_ = std::move(systems);
  model_ = std::move(model);
  parameters_ = std::move(params);
  initial_values_ = std::move(inits);
  run_state_ = RunState{};
  last_run_.reset();
}

// ---- settings --------------------------------------------------------------

std::optional<std::string> Session::parameter_problem(int var, double value) const {
  const ModelVariable& mv = model_->variables()[var];
  const CheckedSystem& sys = *model_->systems()[mv.system];
  if (!sys.block) return std::nullopt;
  if (auto why = check_parameter(*sys.block, mv.var, value)) return sys.name + ": " + *why;
  return std::nullopt;
}

void Session::set_parameter(int var, double value) {
  if (!model_ || !model_->variables()[var].settable_by_par()) refuse("not a parameter");
  if (!std::isfinite(value)) refuse("the value must be finite");
  if (auto why = parameter_problem(var, value)) refuse(*why);
  parameters_[var] = value;
}

void Session::set_initial_value(int var, double value) {
  if (!model_ || !model_->variables()[var].is_state()) refuse("not a state");
  if (!std::isfinite(value)) refuse("the value must be finite");
  initial_values_[var] = value;
}

void Session::restore_settings(Overrides parameters, Overrides initial_values) {
  parameters_ = std::move(parameters);
  initial_values_ = std::move(initial_values);
}

double Session::setting(int var) const {
  const ModelVariable& mv = model_->variables()[var];
  const Overrides& set = mv.settable_by_par() ? parameters_ : initial_values_;
  auto it = set.find(var);
  return it != set.end() ? it->second : mv.default_value;
}

std::optional<double> Session::current_value(int var) const {
  const ModelVariable& mv = model_->variables()[var];
  if (mv.settable_by_par()) return setting(var);
  if (run_state_.valid) return mv.kind == VarKind::Time ? run_state_.t : run_state_.slots[mv.slot];
  if (mv.is_state()) return setting(var);
  return std::nullopt;
}

std::optional<double> Session::current_time() const {
  if (run_state_.valid) return run_state_.t;
  return std::nullopt;
}

// Six digits: a run's settings are told apart at a glance ("m3 = 0.0208333");
// `par` shows them in full.
constexpr int kChangedDigits = 6;

bool Session::names_time(std::string_view key) const {
  return key == "t" && (!model_ || model_->resolve_name(std::string(key)).empty());
}

std::vector<Diagnostic> Session::why_not_finite() const {
  if (!run_state_.valid || !model_) return {};
  return non_finite_notes(*model_, run_state_.slots);
}

// ---- runs ------------------------------------------------------------------

std::shared_ptr<const Results> Session::simulate(const RunRequest& request,
                                                const std::vector<int>& store,
                                                const std::function<void(double)>& progress) {
  const Model& m = *model_;
  Simulator sim(m, settings_);
  if (progress) sim.progress = progress;
  const Simulating simulating(*this);
  // On a copy: a refused run must leave the state of the last kept run, which
  // `disp` shows and `simu cont` goes on from.
  RunState state = run_state_;
  Results r = sim.run(state, parameters_, initial_values_, request, store, &interrupt_);
  if (r.failure && !r.interrupted && r.rows() <= 1 && r.stats.steps == 0)
    return std::make_shared<const Results>(std::move(r));  // refused: not a run to keep
  run_state_ = std::move(state);
  if (!request.resume) last_run_ = request;
  return keep(std::move(r));
}

std::shared_ptr<const Results> Session::keep(Results r) {
  return keep(std::move(r), parameters_, initial_values_);
}

std::shared_ptr<const Results> Session::keep(Results r, const Overrides& parameters,
                                             const Overrides& initial_values) {
  const Model& m = *model_;
  r.number = ++run_count_;
  for (const auto* set : {&parameters, &initial_values})
    for (const auto& [var, value] : *set)
      if (value != m.variables()[var].default_value)
        r.changed.push_back(m.display_name(var) + " = " + format_number(value, kChangedDigits));
  std::sort(r.changed.begin(), r.changed.end());
  for (const auto& sys : m.systems()) {
    // A block is shown with its type when its name differs ("left=arm").
    std::string type = sys->block ? sys->source->name() : "";
    if (type.rfind("<block ", 0) == 0) type = type.substr(7, type.size() - 8);
    r.systems.push_back(type.empty() || ast::lower(type) == sys->key ? sys->name : sys->name + "=" + type);
  }
  runs_.push_back({r.number, std::make_shared<const Results>(std::move(r))});
  if (runs_.size() > kKeptRuns) runs_.pop_front();
  return runs_.back().results;
}

// ---- macros ----------------------------------------------------------------

std::vector<std::string> Session::macro_names() const {
  std::vector<std::string> out;
  for (const auto& [key, m] : macros_) out.push_back(m.name);
  return out;
}

const std::string* Session::macro_argument(const std::string& key) const {
  if (frames_.empty()) return nullptr;
  const auto& args = frames_.back().arguments;
  auto it = args.find(key);
  return it != args.end() ? &it->second : nullptr;
}

std::optional<double> Session::macro_variable(const std::string& key) const {
  auto it = variables_.find(key);
  if (it == variables_.end()) return std::nullopt;
  return it->second;
}

const std::string* Session::last_arguments(std::string_view verb) const {
  auto it = last_args_.find(std::string(verb));
  return it != last_args_.end() ? &it->second : nullptr;
}

std::vector<fs::path> Session::search_path() const {
  std::vector<fs::path> dirs = {fs::path(".")};
  if (!frames_.empty() && frames_.back().directory != fs::path("."))
    dirs.push_back(frames_.back().directory);
  if (const char* p = std::getenv("CLYDE_PATH")) {
    std::stringstream ss(p);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.emplace_back(d);
  }
  return dirs;
}

std::optional<double> Session::name_value(const ast::Ref& r, const SourcePtr& src,
                                          Diagnostics& diags) {
  return name_value_at(frames_.size(), r, src, diags);
}

std::optional<double> Session::name_value_at(size_t level, const ast::Ref& r, const SourcePtr& src,
                                             Diagnostics& diags) {
  if (!r.system) {
    if (level > 0) {
      const auto& args = frames_[level - 1].arguments;
      if (auto it = args.find(r.name.key); it != args.end()) {
        // A macro argument stands for the text it was given.
        auto arg = std::make_shared<const Source>("<argument " + r.name.text + ">", it->second);
        Diagnostics inner;
        auto expr = parse_expression(arg, 0, static_cast<uint32_t>(it->second.size()), inner);
        std::optional<double> v;
        if (expr)
          v = evaluate_constant(*expr, arg,
                                [&](const ast::Ref& inner_ref, Diagnostics& d) {
                                  return name_value_at(level - 1, inner_ref, arg, d);
                                },
                                inner);
        if (v) return v;
        diags.error(src, r.name.offset,
                    "the macro argument '" + r.name.text + "' = '" + it->second + "' is not a number",
                    r.name.length());
        return std::nullopt;
      }
    }
    if (auto it = variables_.find(r.name.key); it != variables_.end()) return it->second;
  }
  if (model_) {
    std::vector<int> found;
    if (r.system) {
      const int v = model_->find_variable(r.name.key, model_->find_system(r.system->key));
      if (v >= 0) found.push_back(v);
    } else {
      found = model_->resolve_name(r.name.key);
    }
    if (found.size() == 1)
      if (auto v = current_value(found[0])) return v;
    if (!r.system && names_time(r.name.key))
      if (auto t = current_time()) return t;  // the time, declared or not
  }
  std::vector<std::string> known;
  if (model_)
    for (const ModelVariable& v : model_->variables()) known.push_back(v.name);
  for (const auto& [key, value] : variables_) known.push_back(key);
  if (level > 0)
    for (const auto& [key, text] : frames_[level - 1].arguments) known.push_back(key);
  diags.error(src, r.name.offset,
              "'" + r.name.text + "' has no value here" + did_you_mean(r.name.text, known) +
                  " (a command's numbers may use constants, macro arguments, LET variables and "
                  "model variables; 'quoted text' is written as it is)",
              r.name.length());
  return std::nullopt;
}

}  // namespace clyde::interp
