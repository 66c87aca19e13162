// A model as an ODE for the integrator: y' = f(t, y) evaluated by the
// right-hand-side tape over a run's slots, with the locked modes' root
// functions, and df/dy by automatic differentiation of that tape (with
// blocks' units differenced or differentiated by the block) for the
// implicit solvers' Newton iterations. Non-finite derivatives are reported as recoverable failures and
// the slots of that evaluation kept, so a failure can name what went bad.
#pragma once

#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "interpreter/system/block.hpp"
#include "interpreter/solvers/integrator.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/run/simulator.hpp"
#include "interpreter/run/tape_jacobian.hpp"

namespace clyde::interp {

class ModelOde final : public OdeProblem {
 public:
  ModelOde(const Model& m, RunState& st, const std::atomic<bool>* interrupt = nullptr)
      : m_(m), st_(st), interrupt_(interrupt), engine_(m, true),
        time_slot_(m.time_slot()), states_(m.state_slots().data()),
        derivatives_(m.derivative_slots().data()), n_states_(m.state_slots().size()),
        n_derivatives_(m.derivative_slots().size()) {}

  // Puts time and continuous states into the slots.
  void load(double t, const double* y) {
    double* s = st_.slots.data();
    s[time_slot_] = t;
    for (size_t i = 0; i < n_states_; ++i) s[states_[i]] = y[i];
  }

  int rhs(double t, const double* y, double* ydot) override {
    ++calls;
    if (interrupt_ && interrupt_->load(std::memory_order_relaxed)) return -1;
    load(t, y);
    const double* s = st_.slots.data();
    run(m_.rhs(), st_.slots.data(), st_.modes.data());
    // 0 * v is 0 for a finite v and NaN for an infinite or NaN one: one
    // multiply and add a derivative rather than a test and branch.
    double finite = 0;
    for (size_t i = 0; i < n_derivatives_; ++i) {
      ydot[i] = s[derivatives_[i]];
      finite += 0.0 * ydot[i];
    }
    if (finite == 0) return 0;
    bad_time = t;
    bad_call = calls;
    bad_slots = st_.slots;
    return 1;  // recoverable: a smaller step may avoid it
  }

  int roots(double t, const double* y, double* g) override {
    load(t, y);
    run(m_.rhs(), st_.slots.data(), st_.modes.data());
    mode_roots(m_.modes(), st_.slots.data(), st_.modes.data(), g);
    // The blocks' switching functions after the modes' roots.
    double* gs = g + m_.mode_root_count();
    const auto& sw = m_.switches();
    for (size_t k = 0; k < sw.size(); ++k) gs[k] = st_.slots[sw[k].slot];
    return 0;
  }

  JacobianOffer jacobian_offer() override {
    if (!band_known_) {
      band_ = rhs_band(m_);
      band_known_ = true;
    }
    return {true, band_.lower, band_.upper};
  }

  int jacobian(double t, const double* y, const JacobianView& out) override;
  std::string jacobian_method() const override;

  long calls = 0;
  long jacobian_calls = 0;
  double bad_time = std::numeric_limits<double>::quiet_NaN();
  long bad_call = 0;  // the number of that evaluation (calls then)
  std::vector<double> bad_slots;  // the slots of the last non-finite evaluation

 private:
  const Model& m_;
  RunState& st_;
  const std::atomic<bool>* interrupt_;
  TapeJacobian engine_;
  // The model's slot lists, read at every evaluation (the model does not
  // change while this exists).
  uint32_t time_slot_;
  const uint32_t *states_, *derivatives_;
  size_t n_states_, n_derivatives_;
  Band band_;
  bool band_known_ = false;
  // Seeds of the last layout asked for: one state per direction (dense),
  // or Curtis-Powell-Reed groups (band).
  int groups_for_ = -2;
  std::vector<std::vector<uint32_t>> groups_;
  Eigen::MatrixXd compressed_;
  std::vector<int> differenced_blocks_;
};

// Writes every parameter's current value (set or default) into the slots.
void set_parameters(const Model& m, RunState& st, const Overrides& parameters);

// Evaluates what depends on parameters only: the per-run tape, and each
// block's start(). Returns "" or why the run cannot begin.
std::string start_run(const Model& m, RunState& st);

// Prepares a fresh run state: slots with defaults, the given parameter
// values, initial values, then start_run(). Returns "" or an error.
std::string prepare_run(const Model& m, RunState& st, const Overrides& parameters,
                        const Overrides& initial_values, double t0);

}  // namespace clyde::interp
