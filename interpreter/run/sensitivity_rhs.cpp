#include "interpreter/run/sensitivity_rhs.hpp"

#include <algorithm>

#include "interpreter/run/tape_jacobian.hpp"

namespace clyde::interp {

ModelSensitivity::ModelSensitivity(const Model& m, RunState& st, const std::vector<int>& parameters,
                                   const std::atomic<bool>* interrupt)
    : m_(m), st_(st), ode_(m, st, interrupt), np_(parameters.size()) {
  // The per-run tape over duals, each parameter's slot seeded: what its
  // derived constants (and any state it sets) move by. Run on a copy of the
  // slots, whose values are the run's already.
  const size_t n_slots = m.slot_count();
  for (size_t first = 0; first < np_; first += kDualWidth) {
    const size_t width = std::min<size_t>(kDualWidth, np_ - first);
    s_.resize(n_slots);
    for (size_t i = 0; i < n_slots; ++i) s_[i] = DualValue(st.slots[i]);
    for (size_t k = 0; k < width; ++k)
      s_[m.variables()[static_cast<size_t>(parameters[first + k])].slot].d[k] = 1;
    run_dual(m.per_run(), s_.data(), st.modes.data(), calls_);
    std::vector<Seed> seeds;
    for (size_t i = 0; i < n_slots; ++i)
      if (std::any_of(s_[i].d.begin(), s_[i].d.end(), [](double z) { return z != 0; }))
        seeds.push_back({static_cast<uint32_t>(i), s_[i].d});
    seeds_.push_back(std::move(seeds));
  }
  note_differenced();
}

std::vector<double> ModelSensitivity::initial() const {
  const std::vector<uint32_t>& states = m_.state_slots();
  const size_t n = states.size();
  std::vector<double> s0(np_ * n, 0.0);
  for (size_t pass = 0; pass < seeds_.size(); ++pass)
    for (const Seed& sd : seeds_[pass])
      for (size_t i = 0; i < n; ++i)
        if (states[i] == sd.slot)
          for (size_t k = 0; k < kDualWidth && pass * kDualWidth + k < np_; ++k)
            s0[(pass * kDualWidth + k) * n + i] = sd.d[k];
  return s0;
}

void ModelSensitivity::seed(size_t pass, double t, const double* y, const double* const* s) {
  const size_t n_slots = m_.slot_count();
  s_.resize(n_slots);
  for (size_t i = 0; i < n_slots; ++i) s_[i] = DualValue(st_.slots[i]);
  for (const Seed& sd : seeds_[pass]) s_[sd.slot].d = sd.d;
  s_[m_.time_slot()] = DualValue(t);
  const std::vector<uint32_t>& states = m_.state_slots();
  const size_t first = pass * kDualWidth, width = std::min<size_t>(kDualWidth, np_ - first);
  for (size_t i = 0; i < states.size(); ++i) {
    DualValue& x = s_[states[i]];
    x.v = y[i];
    x.d.fill(0);
    for (size_t k = 0; k < width; ++k) x.d[k] = s[first + k][i];
  }
}

void ModelSensitivity::note_differenced() { add_differenced_blocks(m_, calls_, differenced_); }

int ModelSensitivity::sensitivity_rhs(double t, const double* y, const double* const* s, double* const* sdot) {
  ++sensitivity_calls;
  const std::vector<uint32_t>& ders = m_.derivative_slots();
  calls_.clear();  // a new point: the block units' Jacobians again
  bool finite = true;
  for (size_t pass = 0; pass < seeds_.size(); ++pass) {
    seed(pass, t, y, s);
    run_dual(m_.rhs(), s_.data(), st_.modes.data(), calls_);
    const size_t first = pass * kDualWidth, width = std::min<size_t>(kDualWidth, np_ - first);
    for (size_t k = 0; k < width; ++k)
      for (size_t i = 0; i < ders.size(); ++i) {
        const double v = s_[ders[i]].d[k];
        finite = finite && std::isfinite(v);
        sdot[first + k][i] = v;
      }
  }
  note_differenced();
  return finite ? 0 : 1;
}

void ModelSensitivity::outputs(double t, const double* y, const double* const* s,
                               const std::vector<uint32_t>& slots, std::vector<double>& values,
                               Eigen::MatrixXd& d) {
  calls_.clear();
  values.resize(slots.size());
  d.resize(static_cast<Eigen::Index>(slots.size()), static_cast<Eigen::Index>(np_));
  for (size_t pass = 0; pass < seeds_.size(); ++pass) {
    seed(pass, t, y, s);
    run_dual(m_.rhs(), s_.data(), st_.modes.data(), calls_);
    run_dual(m_.rest(), s_.data(), st_.modes.data(), calls_);
    const size_t first = pass * kDualWidth, width = std::min<size_t>(kDualWidth, np_ - first);
    for (size_t r = 0; r < slots.size(); ++r) {
      values[r] = s_[slots[r]].v;
      for (size_t k = 0; k < width; ++k)
        d(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(first + k)) = s_[slots[r]].d[k];
    }
  }
  note_differenced();
}

}  // namespace clyde::interp
