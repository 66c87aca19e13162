// The tape run over dual numbers (ops/dual.hpp): the values of a run and
// their derivatives along kDualWidth directions at once, every mode locked,
// so that a locked operation differentiates the branch it is locked in.
// Plain operations are the rows of op_table.hpp expanded once more; a native
// block's unit (Op::Call) is differentiated by the block's own jacobian()
// where it has one, else by central differences of the unit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "interpreter/compile/tape.hpp"
#include "interpreter/ops/dual.hpp"

namespace clyde::interp {

// Directions per pass. 8 tangents fill two AVX registers; the arm's six
// states take one pass.
inline constexpr int kDualWidth = 8;
using DualValue = ad::Dual<kDualWidth>;

// What the block calls' derivatives cost and came from, kept across the
// passes of one Jacobian at one point (every pass sees the same values, so
// a unit's Jacobian is computed once and its columns reused). clear() when
// the point changes.
class CallDerivatives {
 public:
  // One-sided differences (step sqrt(eps) times the scale, about 1e-8
  // relative) instead of central ones (cbrt(eps), about 1e-11): half the
  // unit evaluations, for a Newton matrix, which needs only a few digits.
  explicit CallDerivatives(bool one_sided = false) : one_sided_(one_sided) {}
  void clear();
  // The calls (indices into Tape::calls) that were differenced, and the
  // number of unit evaluations that took.
  const std::vector<int>& differenced() const { return differenced_; }
  long unit_evaluations() const { return unit_evaluations_; }

  // Runs call `index` over the dual slots.
  void run(const std::vector<BlockCall>& calls, uint32_t index, DualValue* s);

 private:
  struct Unit {
    bool ready = false;          // values and Jacobian at this point known
    bool own = false;            // from the block's jacobian()
    std::vector<double> values;  // the block's variables at the point
    std::vector<double> result;  // the unit's writes there
    Eigen::MatrixXd d;           // d writes / d variables
    std::vector<char> have;      // per variable: its column is computed
  };
  std::vector<Unit> units_;
  std::vector<int> differenced_;
  long unit_evaluations_ = 0;
  bool one_sided_ = false;
  std::vector<uint32_t> identity_;
  std::vector<double> x_, up_;  // scratch
  std::vector<DualValue> out_;
};

// Evaluates `tape` over dual slots with every mode locked at `modes`.
void run_dual(const Tape& tape, DualValue* slots, const double* modes, CallDerivatives& calls);

}  // namespace clyde::interp
