#include "interpreter/compile/dual_tape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "interpreter/system/block.hpp"

namespace clyde::interp {

void CallDerivatives::clear() {
  for (Unit& u : units_) u.ready = false;
  differenced_.clear();
  unit_evaluations_ = 0;
}

namespace {

// The central difference's step for a variable of value x. Its truncation
// error is O(h^2 f''') and its rounding error O(eps f / h); the sum is
// smallest near h = cbrt(eps) times the variable's scale, a relative error
// of about eps^(2/3) (1e-11) instead of the one-sided sqrt(eps) (1e-8).
// The scale is |x|, but at least 1 so that a variable at 0 still moves.
// The step is made exactly representable so that (x + h) - (x - h) is 2h.
// One-sided, the error is O(h f'') + O(eps f / h), smallest near sqrt(eps).
double step_for(double x, bool one_sided) {
  static const double kCbrtEps = std::cbrt(std::numeric_limits<double>::epsilon());
  static const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());
  const double h = (one_sided ? kSqrtEps : kCbrtEps) * std::max(std::fabs(x), 1.0);
  volatile double up = x + h;  // volatile: keeps the compiler from folding (x + h) - x
  return up - x;
}

// Parameters keep their derived constants in the block (the caller
// differences start()); discrete variables hold between events, constant
// to the solver: neither is differenced.
bool constant_for_solver(BlockVarKind k) {
  return k == BlockVarKind::Parameter || k == BlockVarKind::Discrete;
}

}  // namespace

void CallDerivatives::run(const std::vector<BlockCall>& calls, uint32_t index, DualValue* s) {
  const BlockCall& call = calls[index];
  Block& block = *call.block;
  const std::vector<BlockVariable>& vars = block.variables();
  const BlockUnit& unit = block.units()[static_cast<size_t>(call.unit)];
  const size_t nv = vars.size(), nw = unit.writes.size();
  if (units_.size() <= index) units_.resize(index + 1);
  if (identity_.size() < nv) {
    identity_.resize(nv);
    std::iota(identity_.begin(), identity_.end(), 0u);
  }
  Unit& u = units_[index];
  if (!u.ready) {
    u.values.resize(nv);
    for (size_t v = 0; v < nv; ++v) u.values[v] = s[call.slots[v]].v;
    std::vector<double> x = u.values;
    BlockValues values(x.data(), identity_.data());
    block.evaluate(call.unit, values);
    ++unit_evaluations_;
    u.result.resize(nw);
    for (size_t w = 0; w < nw; ++w) u.result[w] = x[static_cast<size_t>(unit.writes[w])];
    u.d.setZero(static_cast<Eigen::Index>(nw), static_cast<Eigen::Index>(nv));
    x = u.values;
    BlockValues at(x.data(), identity_.data());
    u.own = block.jacobian(call.unit, at, u.d);
    u.have.assign(nv, u.own ? 1 : 0);
    // What the unit writes is not a variable it depends on.
    for (int w : unit.writes) u.have[static_cast<size_t>(w)] = 1;
    u.ready = true;
  }
  // The columns this pass needs: variables with a tangent (parameters keep
  // their derived constants in the block: the caller differences start()).
  std::vector<double>& x = x_;
  for (size_t v = 0; v < nv; ++v) {
    if (u.have[v] || constant_for_solver(vars[v].kind)) continue;
    const auto& t = s[call.slots[v]].d;
    if (std::all_of(t.begin(), t.end(), [](double z) { return z == 0; })) continue;
    if (std::find(differenced_.begin(), differenced_.end(), static_cast<int>(index)) ==
        differenced_.end())
      differenced_.push_back(static_cast<int>(index));
    const double h = step_for(u.values[v], one_sided_);
    x = u.values;
    BlockValues values(x.data(), identity_.data());
    x[v] = u.values[v] + h;
    block.evaluate(call.unit, values);
    up_.resize(nw);
    for (size_t w = 0; w < nw; ++w) up_[w] = x[static_cast<size_t>(unit.writes[w])];
    if (one_sided_) {
      ++unit_evaluations_;
      for (size_t w = 0; w < nw; ++w)
        u.d(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(v)) = (up_[w] - u.result[w]) / h;
    } else {
      x = u.values;
      x[v] = u.values[v] - h;
      block.evaluate(call.unit, values);
      unit_evaluations_ += 2;
      for (size_t w = 0; w < nw; ++w)
        u.d(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(v)) =
            (up_[w] - x[static_cast<size_t>(unit.writes[w])]) / (2 * h);
    }
    u.have[v] = 1;
  }
  // The writes: their values, and the chain rule through d, a column (a
  // variable with a tangent: few in a pass) at a time.
  out_.assign(nw, DualValue());
  for (size_t w = 0; w < nw; ++w) out_[w].v = u.result[w];
  for (size_t v = 0; v < nv; ++v) {
    if (constant_for_solver(vars[v].kind)) continue;
    const auto& t = s[call.slots[v]].d;
    if (std::all_of(t.begin(), t.end(), [](double z) { return z == 0; })) continue;
    const double* col = u.d.col(static_cast<Eigen::Index>(v)).data();
    for (size_t w = 0; w < nw; ++w) {
      if (col[w] == 0) continue;
      for (int k = 0; k < kDualWidth; ++k) out_[w].d[k] += col[w] * t[k];
    }
  }
  for (size_t w = 0; w < nw; ++w) s[call.slots[static_cast<size_t>(unit.writes[w])]] = out_[w];
}

// The same expansion as compile/tape.cpp's execute() with modes locked.
void run_dual(const Tape& tape, DualValue* s, const double* modes, CallDerivatives& calls) {
  CLYDE_OPS_USING;
  for (const Instr& in : tape.code) {
    const DualValue a = s[in.a];
#define CLYDE_DUAL_PLAIN(Name, name, operands, value) \
  case Op::Name: {                                    \
    [[maybe_unused]] const DualValue& b = s[in.b];    \
    [[maybe_unused]] const DualValue& c = s[in.c];    \
    s[in.dst] = (value);                              \
    break;                                            \
  }
#define CLYDE_DUAL_LOCKED(Name, name, operands, Plain, roots, mode, value) \
  case Op::Name: {                                                        \
    [[maybe_unused]] const DualValue& b = s[in.b];                        \
    const double m = modes[in.c];                                         \
    s[in.dst] = (value);                                                  \
    break;                                                                \
  }
#define CLYDE_DUAL_SPECIAL(...)
    switch (in.op) {
      CLYDE_OPS(CLYDE_DUAL_PLAIN, CLYDE_DUAL_SPECIAL, CLYDE_DUAL_LOCKED)
      case Op::SinCos: {
        const DualValue sa = sin(a), ca = cos(a);
        s[in.dst] = sa;
        s[in.c] = ca;
        break;
      }
      case Op::Call: calls.run(*tape.calls, in.c, s); break;
      case Op::Count: break;
    }
#undef CLYDE_DUAL_PLAIN
#undef CLYDE_DUAL_LOCKED
#undef CLYDE_DUAL_SPECIAL
  }
}

}  // namespace clyde::interp
