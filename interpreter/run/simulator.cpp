#include "interpreter/run/simulator.hpp"

#include "interpreter/run/block_events.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/run/non_finite.hpp"
#include "interpreter/text/number_format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace clyde::interp {
namespace {

constexpr int kMaxModeIterations = 32;

// Ten digits: enough to tell times and values apart in a message.
std::string number(double x) { return format_number(x, kMessageDigits); }

class Run {
 public:
  Run(const Model& m, const SolverSettings& settings, RunState& st, const RunRequest& req,
      const std::vector<int>& store, const std::atomic<bool>* interrupt,
      const std::function<void(double)>& progress)
      : m_(m), settings_(settings), st_(st), req_(req), store_(store), interrupt_(interrupt),
        progress_(progress), problem_(m, st, interrupt), blocks_(m, st, problem_) {}

  Results go(const Overrides& parameters, const Overrides& initial_values) {
    const auto wall_start = std::chrono::steady_clock::now();
    setup_results();
    initialise(parameters, initial_values);
    simulate();
    r_.rhs_calls = problem_.calls;
    if (integrator_) r_.stats = integrator_->stats();
    r_.t_reached = t_;
    st_.t = t_;
    st_.valid = true;
    r_.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return std::move(r_);
  }

 private:
  void setup_results() {
    r_.settings = settings_;
    for (int v : store_) {
      r_.variables.push_back(v);
      r_.names.push_back(m_.display_name(v));
    }
    for (size_t v = 0; v < m_.variables().size(); ++v)
      if (m_.variables()[v].kind == VarKind::Time) {
        r_.time_aliases.push_back(m_.display_name(static_cast<int>(v)));
        r_.time_aliases.push_back(m_.qualified_name(static_cast<int>(v)));
      }
  }

  void initialise(const Overrides& parameters, const Overrides& initial_values) {
    const bool resume = req_.resume && st_.valid && st_.slots.size() == m_.slot_count();
    if (resume) {
      t_ = st_.t;
      // Parameters take their current values at every start, also when resuming.
      set_parameters(m_, st_, parameters);
    } else {
      t_ = req_.t0;
      start_error_ = prepare_run(m_, st_, parameters, initial_values, t_);
    }
    t_end_ = req_.t1;
    dt_ = req_.dt > 0 ? req_.dt : (t_end_ - t_) / 1000;
    r_.t_start = t_;
    r_.t_end = t_end_;
    t_start_ = t_;

    y_.resize(m_.state_slots().size());
    for (size_t i = 0; i < y_.size(); ++i) y_[i] = st_.slots[m_.state_slots()[i]];
    st_.slots[m_.time_slot()] = t_;
    if (resume) start_error_ = start_run(m_, st_);
    // The store points are counted from span / dt_, which must be a number.
    if (start_error_.empty() && !std::isfinite((t_end_ - t_) / dt_))
      start_error_ = "the interval from " + number(t_) + " to " + number(t_end_) +
                     " is too long: its length is beyond the largest number";
    if (start_error_.empty()) update_modes({});
    note_conditions();
  }

  // What each WHEN condition is now. A condition true at the start does not
  // fire: a WHEN fires when its condition becomes true.
  void note_conditions() {
    when_true_.assign(m_.whens().size(), 0);
    if (!start_error_.empty()) return;
    for (size_t w = 0; w < when_true_.size(); ++w)
      when_true_[w] = st_.slots[m_.whens()[w].condition] != 0;
  }

  // Re-evaluates every mode at (t_, y_); `forced` holds the values decided
  // by crossing directions. Repeats while a change of one mode changes
  // another.
  void update_modes(const std::vector<double>& forced) {
    if (m_.modes().empty()) return;
    const double* f = forced.empty() ? nullptr : forced.data();
    std::vector<double> before;
    for (int i = 0; i < kMaxModeIterations; ++i) {
      before = st_.modes;
      problem_.load(t_, y_.data());
      run_updating(m_.rhs(), st_.slots.data(), st_.modes.data(), f);
      if (before == st_.modes) return;
    }
  }

  // Evaluates everything at (t_, y_) and appends a row.
  void record() {
    problem_.load(t_, y_.data());
    run(m_.rhs(), st_.slots.data(), st_.modes.data());
    run(m_.rest(), st_.slots.data(), st_.modes.data());
    r_.time.push_back(t_);
    for (int v : store_) r_.data.push_back(st_.slots[m_.variables()[v].slot]);
  }

  bool any_due() const {
    for (double ts : st_.next_sample)
      if (ts == t_) return true;
    return false;
  }

  double next_sample() const {
    double t = std::numeric_limits<double>::infinity();
    for (double ts : st_.next_sample)
      if (ts > t_ && ts < t) t = ts;
    return t;
  }

  // Runs the DISCRETE systems in `due` (one event program pass, as if
  // alone); false after a failure.
  bool sample_discrete(const std::vector<char>& due) {
    if (std::find(due.begin(), due.end(), 1) == due.end()) return true;
    problem_.load(t_, y_.data());
    for (const EventSegment& seg : m_.events())
      if (seg.discrete < 0 || due[seg.discrete]) run(seg.tape, st_.slots.data(), st_.modes.data());
    for (size_t d = 0; d < due.size(); ++d) {
      if (!due[d]) continue;
      const DiscreteSystem& ds = m_.discrete()[d];
      for (size_t i = 0; i < ds.states.size(); ++i) st_.slots[ds.states[i]] = st_.slots[ds.next[i]];
      const double next = st_.slots[ds.tsamp];
      const CheckedSystem& sys = *m_.systems()[ds.system];
      if (!(next > t_)) {
        fail("the sampling time of " + sys.kind_text() + " did not advance: " +
                 sys.vars[sys.tsamp_var].name + " = " + number(next) + " at t = " + number(t_),
             {});
        return false;
      }
      st_.next_sample[d] = next;
    }
    return true;
  }

  // Runs the DISCRETE systems and sampled blocks due at t_ in the model's
  // evaluation order (the DISCRETE systems between two blocks in one pass),
  // then the blocks' on_event; false after a failure.
  bool sample(bool start = false) {
    const size_t nd = m_.discrete().size();
    std::vector<char> due(nd);
    for (size_t d = 0; d < nd; ++d) due[d] = st_.next_sample[d] == t_;
    for (size_t k = 0; k < m_.sampled_blocks().size(); ++k) {
      if (st_.next_sample[nd + k] != t_) continue;
      const size_t at = m_.block_position(m_.sampled_blocks()[k]);
      std::vector<char> before(nd, 0);
      for (size_t d = 0; d < nd; ++d)
        if (due[d] && m_.discrete_position(static_cast<int>(d)) < at) before[d] = 1, due[d] = 0;
      if (!sample_discrete(before)) return false;
      if (std::string error = blocks_.sample(static_cast<int>(k), t_, y_); !error.empty()) {
        fail(error, {});
        return false;
      }
    }
    if (!sample_discrete(due)) return false;
    update_modes({});
    return settle_blocks(start, nullptr, {});
  }

  // The blocks' on_event at t_ (BlockEvents::settle); the modes decided
  // again when a block changed something. False after a failure.
  bool settle_blocks(bool start, const std::vector<int>* root_directions,
                     const std::vector<double>& forced) {
    bool changed = false;
    const std::string error =
        blocks_.settle(t_, y_, start, root_directions, r_.events, kMaxEventsKept, changed);
    if (!error.empty()) {
      fail(error, {});
      return false;
    }
    if (changed) update_modes(forced);
    return true;
  }

  void fail(std::string message, std::vector<Diagnostic> notes) {
    Diagnostic d;
    d.message = std::move(message);
    d.notes = std::move(notes);
    r_.failure = d;
  }

  // Derivatives at the start must be finite, or no solver can begin.
  bool check_start() {
    if (y_.empty()) return true;
    std::vector<double> ydot(y_.size());
    if (problem_.rhs(t_, y_.data(), ydot.data()) == 0) return true;
    // An interrupt (Ctrl-C) refuses the evaluation before it is made: there
    // are no bad values to name (found by session_fuzz).
    if (interrupt_ && interrupt_->load()) {
      fail("interrupted at t = " + number(t_), {});
      r_.interrupted = true;
      return false;
    }
    std::string which;
    const auto& sv = m_.state_variables();
    for (size_t i = 0; i < ydot.size(); ++i)
      if (!std::isfinite(ydot[i]))
        which += (which.empty() ? "" : ", ") + std::string("d/dt ") + m_.display_name(sv[i]);
    fail("at t = " + number(t_) + " (the start) the derivatives are not finite: " + which,
         non_finite_notes(m_, problem_.bad_slots));
    return false;
  }

  void restart() {
    if (integrator_) integrator_->start(t_, y_.data());
  }

  static bool is_relation(Op op) {
    return op == Op::LtM || op == Op::LeM || op == Op::GtM || op == Op::GeM || op == Op::EqM ||
           op == Op::NeM;
  }

  // "x < 1 in dx[sw] (sw.t:4) became false", "floor(t) in dx[s] (s.t:5) -> 2".
  std::string switch_text(int mode, double value) const {
    const std::string what = m_.mode_description(mode);
    if (is_relation(m_.modes()[mode].op)) return what + (value != 0 ? " became true" : " became false");
    return what + " -> " + number(value);
  }

  // False after a failure.
  bool on_root() {
    const std::vector<int> dirs = integrator_->root_directions();
    std::vector<double> forced(m_.modes().size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < m_.modes().size(); ++i) {
      const Mode& mode = m_.modes()[i];
      for (int k = 0; k < mode.n_roots; ++k) {
        const int dir = dirs[mode.first_root + k];
        if (dir == 0) continue;
        forced[i] = mode_after_crossing(mode, st_.modes[i], k, dir);
        if (crossed_here_.empty() || crossed_here_.back() != static_cast<int>(i))
          crossed_here_.push_back(static_cast<int>(i));
        // A crossing back to the side a reset already put the mode on
        // (a ball's h, a hair below 0 after its bounce) switches nothing.
        if (forced[i] != st_.modes[i] && r_.events.size() < kMaxEventsKept)
          r_.events.push_back({t_, switch_text(static_cast<int>(i), forced[i])});
      }
    }
    for (size_t k = 0; k < m_.switches().size(); ++k) {
      const int dir = dirs[static_cast<size_t>(m_.mode_root_count()) + k];
      if (dir != 0 && r_.events.size() < kMaxEventsKept)
        r_.events.push_back({t_, m_.switch_description(static_cast<int>(k)) + " crossed zero " +
                                     (dir > 0 ? "rising" : "falling")});
    }
    update_modes(forced);
    return settle_blocks(false, &dirs, forced);
  }

  // After a reset every mode is decided again from the values, except those
  // whose operands sit on their switching point (crossed at this instant, or
  // with a root function at exactly zero): which side they are on is the
  // side the motion after the reset goes to, probed a short step along it.
  // (A ball's `h < 0` is false once it moves up again, though h is still 0.)
  // Returns, per WHEN, whether its condition, false now, holds at the probe:
  // becomes true again too soon after the reset for the solver to see it.
  std::vector<char> settle_modes_after_reset() {
    const size_t n = m_.modes().size();
    std::vector<double> forced(n, std::numeric_limits<double>::quiet_NaN());
    std::vector<char> at_probe(m_.whens().size(), 0);
    if (!y_.empty()) {
      std::vector<double> g(static_cast<size_t>(m_.root_count()));
      problem_.roots(t_, y_.data(), g.data());
      std::vector<int> on_switch = crossed_here_;
      for (size_t i = 0; i < n; ++i) {
        const Mode& mode = m_.modes()[i];
        for (int k = 0; k < mode.n_roots; ++k)
          if (g[mode.first_root + k] == 0) on_switch.push_back(static_cast<int>(i));
      }
      // A midpoint step: exact for a ball's parabola, so a bounce too small
      // to rise above the floor within the step is seen as one.
      std::vector<double> ydot(y_.size()), probe(y_.size());
      const double h = kProbeStep * std::max(1.0, std::abs(t_));
      problem_.rhs(t_, y_.data(), ydot.data());
      for (size_t i = 0; i < y_.size(); ++i) probe[i] = y_[i] + h / 2 * ydot[i];
      problem_.rhs(t_ + h / 2, probe.data(), ydot.data());
      for (size_t i = 0; i < y_.size(); ++i) probe[i] = y_[i] + h * ydot[i];
      const std::vector<double> kept = st_.modes;
      problem_.load(t_, y_.data());
      run_updating(m_.rhs(), st_.slots.data(), st_.modes.data(), nullptr);
      const std::vector<double> now = st_.modes;
      std::vector<char> holds(at_probe.size());
      for (size_t w = 0; w < holds.size(); ++w)
        holds[w] = st_.slots[m_.whens()[w].condition] != 0;
      problem_.load(t_ + h, probe.data());
      run_updating(m_.rhs(), st_.slots.data(), st_.modes.data(), nullptr);
      for (int i : on_switch) forced[i] = st_.modes[i];
      // A switch within the probe step is too close to the restart for the
      // solver to locate: it is taken now.
      for (size_t i = 0; i < n; ++i)
        if (st_.modes[i] != now[i]) forced[i] = st_.modes[i];
      for (size_t w = 0; w < at_probe.size(); ++w)
        at_probe[w] = !holds[w] && st_.slots[m_.whens()[w].condition] != 0;
      st_.modes = kept;
    }
    update_modes(forced);
    return at_probe;
  }

  void zeno(int when, const std::string& how) {
    Diagnostic note;
    note.severity = Severity::Note;
    note.message =
        "the events come ever faster (a Zeno point, as when a bouncing ball comes to rest): "
        "end the run before it, or let the condition stop holding (e.g. 'AND v < -0.01')";
    fail("at t = " + number(t_) + " " + m_.when_description(when) + " " + how +
             "; see 'disp events'",
         {note});
  }

  // Fires every WHEN whose condition became true at t_, and those a reset
  // makes true in turn. Stores the point before the first reset (and sets
  // `reset_here`); false after a failure, with the results so far kept.
  bool fire_whens(bool& reset_here) {
    const std::vector<WhenEvent>& whens = m_.whens();
    for (;;) {
      std::vector<int> fired;
      for (size_t w = 0; w < whens.size(); ++w) {
        const bool now = st_.slots[whens[w].condition] != 0;
        if (now && !when_true_[w]) fired.push_back(static_cast<int>(w));
        when_true_[w] = now;
      }
      if (fired.empty()) return true;
      if (!reset_here) record();
      reset_here = true;
      // Resets ever closer together (a ball coming to rest bounces
      // infinitely often before a finite time) would never finish.
      const double close = kCloseResets * std::max(1.0, std::abs(t_));
      close_resets_ = have_reset_ && t_ - last_reset_time_ <= close ? close_resets_ + 1 : 0;
      have_reset_ = true;
      last_reset_time_ = t_;
      if (close_resets_ >= kMaxCloseResets) {
        zeno(fired.front(), "fired " + std::to_string(kMaxCloseResets) + " times less than " +
                                number(close) + " apart");
        return false;
      }
      // The new values, all from the values at the event.
      problem_.load(t_, y_.data());
      run(m_.rhs(), st_.slots.data(), st_.modes.data());
      run(m_.rest(), st_.slots.data(), st_.modes.data());
      std::vector<std::pair<int, double>> updates;
      for (int w : fired) {
        run(whens[w].tape, st_.slots.data(), st_.modes.data());
        std::string what = m_.when_description(w) + " reset";
        for (size_t k = 0; k < whens[w].resets.size(); ++k) {
          const WhenReset& r = whens[w].resets[k];
          const double v = st_.slots[r.value];
          const std::string name = m_.display_name(r.variable);
          if (!std::isfinite(v)) {
            fail("at t = " + number(t_) + " " + m_.when_description(w) + " gave " + name +
                     " the value " + number(v),
                 {});
            return false;
          }
          what += (k ? ", " : " ") + name + " from " + number(y_[r.state]) + " to " + number(v);
          updates.emplace_back(r.state, v);
        }
        if (r_.events.size() < kMaxEventsKept) r_.events.push_back({t_, what});
      }
      for (const auto& [i, v] : updates) y_[i] = v;
      if (!settle_blocks(false, nullptr, {})) return false;
      const std::vector<char> soon = settle_modes_after_reset();
      for (int w : fired)
        if (soon[w] && whens[w].resets_its_condition) {
          // The solver cannot see a crossing that close to its restart.
          zeno(w, "would fire again less than " +
                      number(kProbeStep * std::max(1.0, std::abs(t_))) + " after its reset");
          return false;
        }
    }
  }

  void simulate() {
    if (settings_.step == 0 && is_fixed_step(settings_.method)) settings_.step = dt_;
    r_.settings = settings_;
    if (!start_error_.empty()) {
      fail(start_error_, {});
      return;
    }
    const bool fresh = !(req_.resume && st_.valid);
    // A fresh run samples everything sampled (each due at t0) and asks the
    // blocks' on_event before its first point.
    if (fresh && (any_due() || m_.any_block_events())) {
      if (any_due() ? !sample(true) : !settle_blocks(true, nullptr, {})) {
        record();
        return;
      }
      note_conditions();
    }
    if (!check_start()) {
      record();
      return;
    }
    record();
    if (!y_.empty()) {
      integrator_ = Integrator::create(settings_, problem_, static_cast<int>(y_.size()),
                                       m_.root_count());
      integrator_->start(t_, y_.data());
    }
    // Communication points t_start + k dt, the last one exactly t_end.
    const double span = t_end_ - t_start_;
    const long n_points = std::max<long>(1, static_cast<long>(std::ceil(span / dt_ - 1e-9)));
    long k = 1;
    auto output_time = [&](long i) { return i >= n_points ? t_end_ : t_start_ + static_cast<double>(i) * dt_; };

    while (t_ < t_end_) {
      if (interrupt_ && interrupt_->load()) {
        fail("interrupted at t = " + number(t_), {});
        r_.interrupted = true;
        return;
      }
      const double tout = output_time(k);
      const double tsample = next_sample();
      const double tstop = std::min(tsample, t_end_);
      const double target = std::min(tout, tstop);
      StepStatus status = StepStatus::Stopped;
      if (integrator_) {
        calls_before_advance_ = problem_.calls;
        status = integrator_->advance(target, tstop, t_, y_.data());
      } else {
        t_ = target;
        status = target == tstop ? StepStatus::Stopped : StepStatus::Reached;
      }
      if (status == StepStatus::Failed) {
        solver_failed();
        return;
      }
      if (status == StepStatus::Reached) t_ = tout;
      if (status == StepStatus::Stopped) t_ = tstop;
      if (progress_) progress_(t_);
      bool changed = false;
      bool reset_here = false;  // a WHEN fired at t_
      crossed_here_.clear();
      if (status == StepStatus::Root) {
        // A model that switches again and again while time hardly advances
        // (chattering: a relay sliding along its switch) would never finish.
        // (Resets that come ever faster are a Zeno point, which fire_whens reports.)
        const double near = kCloseRoots * std::max(1.0, std::fabs(t_));
        const bool close = t_ - last_root_time_ <= near && !(have_reset_ && t_ - last_reset_time_ <= near);
        close_roots_ = close ? close_roots_ + 1 : 0;
        last_root_time_ = t_;
        if (close_roots_ > kMaxCloseRoots) {
          std::string which;
          for (size_t i = 0; i < m_.modes().size(); ++i)
            for (int k = 0; k < m_.modes()[i].n_roots; ++k)
              if (integrator_->root_directions()[m_.modes()[i].first_root + k] != 0) {
                which += (which.empty() ? "" : ", ") + m_.mode_description(static_cast<int>(i));
                break;
              }
          for (size_t k = 0; k < m_.switches().size(); ++k)
            if (integrator_->root_directions()[static_cast<size_t>(m_.mode_root_count()) + k] != 0)
              which += (which.empty() ? "" : ", ") + m_.switch_description(static_cast<int>(k));
          fail("at t = " + number(t_) + " the model switched " + std::to_string(kMaxCloseRoots) +
                   " times, each within " + number(kCloseRoots * std::max(1.0, std::fabs(t_))) +
                   " s of the last (chattering" +
                   (which.empty() ? std::string() : ": " + which) +
                   "): it slides along a switch, which no solver can follow; smooth the switch "
                   "or give the sliding motion an equation of its own; see 'disp events'",
               {});
          record();
          return;
        }
        changed = true;
        if (!on_root()) {
          record();
          return;
        }
        if (!fire_whens(reset_here)) return;
      }
      if (t_ == tsample) {
        if (!sample()) {
          record();
          return;
        }
        changed = true;
        if (!fire_whens(reset_here)) return;
      }
      if (reset_here) {
        record();  // the point after the resets, at the same time as the one before
        if (t_ == tout) ++k;
      } else if (t_ == tout) {
        record();
        ++k;
      }
      if (changed && t_ < t_end_) restart();
    }
  }

  // The first value in evaluation order that is not finite in `slots`:
  // "dx became inf" (the notes show how).
  std::string first_non_finite(const std::vector<double>& slots) const {
    for (int i : m_.order()) {
      const Statement& st = m_.statements()[i];
      for (uint32_t w : st.writes) {
        if (std::isfinite(slots[w])) continue;
        int v = st.variable;
        for (int u : m_.variables_in_slot(w))
          if (m_.variables()[u].system == st.system) {
            v = u;
            break;
          }
        if (v < 0) continue;
        return m_.display_name(v) + " became " + number(slots[w]);
      }
    }
    return "";
  }

  // What happened and where first, the statements that went wrong next, the
  // solver's own words and code last:
  //   values stopped being finite at t = 0.5 (dx became inf)
  //   note: dx[pole] = inf (with t = 0.5)
  //   note: dopri45 stopped at t = 0.5, step size 4e-16: ... (ARK_UNREC_RHSFUNC_ERR)
  // Non-finite values count when the failing call of the solver produced
  // them, whatever its final flag (CVODE cuts the step on each and may end
  // with CV_TOO_MUCH_WORK or CV_CONV_FAILURE instead).
  void solver_failed() {
    const double t = integrator_->current_time();
    const double h = integrator_->current_step();
    if (interrupt_ && interrupt_->load()) {
      fail("interrupted at t = " + number(t), {});
      r_.interrupted = true;
    } else {
      std::string msg;
      std::vector<Diagnostic> notes;
      if (!problem_.bad_slots.empty() && problem_.bad_call > calls_before_advance_) {
        msg = "values stopped being finite at t = " + number(problem_.bad_time);
        if (std::string what = first_non_finite(problem_.bad_slots); !what.empty())
          msg += " (" + what + ")";
        notes = non_finite_notes(m_, problem_.bad_slots);
      } else {
        msg = "the solver could not continue past t = " + number(t);
      }
      Diagnostic solver;
      solver.severity = Severity::Note;
      solver.message = std::string(method_name(settings_.method)) + " stopped at t = " +
                       number(t) + (h != 0 ? ", step size " + number(h) : std::string()) + ": " +
                       integrator_->failure();
      notes.push_back(solver);
      fail(msg, notes);
    }
    // Keep the point the solver reached, so the data ends where it stopped.
    if (!r_.time.empty() && t_ > r_.time.back()) record();
  }

  static constexpr size_t kMaxEventsKept = 10000;
  // Switches closer together than kCloseRoots * max(1, |t|), this many in a
  // row, are chattering (far below any step a solver would take on purpose).
  static constexpr double kCloseRoots = 1e-12;
  static constexpr int kMaxCloseRoots = 100;
  // WHEN resets closer together than kCloseResets * max(1, |t|), this many
  // in a row, are a Zeno point.
  static constexpr double kCloseResets = 1e-12;
  static constexpr int kMaxCloseResets = 100;
  // How far along the motion settle_modes_after_reset() looks, relative to
  // max(1, |t|): far beyond the root finder's precision, far below a step.
  static constexpr double kProbeStep = 1e-8;
  std::vector<char> when_true_;     // per WHEN: its condition at the last look
  std::vector<int> crossed_here_;   // modes whose switch the solver located at t_
  int close_resets_ = 0;
  bool have_reset_ = false;
  double last_reset_time_ = 0;
  int close_roots_ = 0;
  double last_root_time_ = std::numeric_limits<double>::quiet_NaN();

  const Model& m_;
  SolverSettings settings_;
  RunState& st_;
  const RunRequest& req_;
  const std::vector<int>& store_;
  const std::atomic<bool>* interrupt_;
  const std::function<void(double)>& progress_;
  ModelOde problem_;
  BlockEvents blocks_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<double> y_;
  double t_ = 0, t_start_ = 0, t_end_ = 0, dt_ = 0;
  std::string start_error_;  // a block refused to start
  long calls_before_advance_ = 0;  // right-hand sides before the solver's last call
  Results r_;
};

}  // namespace

void set_parameters(const Model& m, RunState& st, const Overrides& parameters) {
  for (size_t i = 0; i < m.variables().size(); ++i) {
    const ModelVariable& v = m.variables()[i];
    if (!v.settable_by_par()) continue;
    auto it = parameters.find(static_cast<int>(i));
    st.slots[v.slot] = it != parameters.end() ? it->second : v.default_value;
  }
}

std::string start_run(const Model& m, RunState& st) {
  run(m.per_run(), st.slots.data(), st.modes.data());
  for (const BlockInstance& b : m.blocks()) {
    BlockValues values(st.slots.data(), b.slots.data());
    std::string error = b.block->start(values);
    if (!error.empty()) return m.systems()[b.system]->name + ": " + error;
  }
  return "";
}

std::string prepare_run(const Model& m, RunState& st, const Overrides& parameters,
                        const Overrides& initial_values, double t0) {
  st.slots = m.initial_slots();
  st.modes.assign(m.modes().size(), 0.0);
  st.next_sample.assign(m.discrete().size() + m.sampled_blocks().size(), t0);
  st.t = t0;
  for (const auto& [v, value] : initial_values) st.slots[m.variables()[v].slot] = value;
  set_parameters(m, st, parameters);
  st.slots[m.time_slot()] = t0;
  return start_run(m, st);
}

Results Simulator::run(RunState& state, const Overrides& parameters,
                       const Overrides& initial_values, const RunRequest& request,
                       const std::vector<int>& store, const std::atomic<bool>* interrupt) {
  Run r(model_, settings_, state, request, store, interrupt, progress);
  return r.go(parameters, initial_values);
}

}  // namespace clyde::interp
