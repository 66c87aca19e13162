// model_jacobian(): columns of states and time through the right-hand-side
// and rest tapes by automatic differentiation; columns of parameters and
// free inputs through the per-run tape as well, except where a block's
// start() derives constants from the parameter (the stiffness of a spring
// from E and I), which the tapes cannot see: those columns are central
// differences of the whole start of a run.
#include "interpreter/run/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "interpreter/run/model_ode.hpp"
#include "interpreter/run/tape_jacobian.hpp"
#include "interpreter/system/block.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

std::string JacobianMethod::description() const {
  std::string s = tape_ad ? "automatic differentiation of the tapes" : "";
  if (!differenced.empty())
    s += (s.empty() ? "central differences for " : "; central differences for ") +
         join(differenced, ", ");
  return s.empty() ? "nothing to differentiate" : s;
}

namespace {

// The slots of the blocks' parameters: what start() reads.
std::vector<char> block_parameter_slots(const Model& m) {
  std::vector<char> is(m.slot_count(), 0);
  for (const BlockInstance& b : m.blocks()) {
    const auto& vars = b.block->variables();
    for (size_t v = 0; v < vars.size(); ++v)
      if (vars[v].kind == BlockVarKind::Parameter) is[b.slots[v]] = 1;
  }
  return is;
}

// Slots after the start of a run and one evaluation of the continuous
// tapes at the point of `st` with `slot` moved to `value`; false when the
// start fails there (a parameter outside its range).
bool evaluate_moved(const Model& m, const RunState& st, uint32_t slot, double value,
                    std::vector<double>& out) {
  RunState c = st;
  c.slots[slot] = value;
  if (!start_run(m, c).empty()) return false;
  run(m.rhs(), c.slots.data(), c.modes.data());
  run(m.rest(), c.slots.data(), c.modes.data());
  out = std::move(c.slots);
  return true;
}

// A parameter's column by central differences of the run's start (step as
// in dual_tape.cpp: cbrt(eps) times the value's scale); one-sided where
// one side is outside the parameter's range.
void difference_column(const Model& m, const RunState& st, uint32_t slot,
                       std::span<const uint32_t> rows, Eigen::Ref<Eigen::VectorXd> col) {
  const double x = st.slots[slot];
  const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(std::fabs(x), 1.0);
  std::vector<double> up, down;
  const bool has_up = evaluate_moved(m, st, slot, x + h, up);
  const bool has_down = evaluate_moved(m, st, slot, x - h, down);
  if (!has_up) up = st.slots;
  if (!has_down) down = st.slots;
  const double span = (has_up ? h : 0) + (has_down ? h : 0);
  for (size_t r = 0; r < rows.size(); ++r)
    col(static_cast<Eigen::Index>(r)) =
        span > 0 ? (up[rows[r]] - down[rows[r]]) / span : std::numeric_limits<double>::quiet_NaN();
  // The blocks keep what their last start() derived: derive it again from
  // the unmoved parameters.
  RunState again = st;
  start_run(m, again);
}

}  // namespace

Eigen::MatrixXd model_jacobian(const Model& m, RunState& st, std::span<const uint32_t> columns,
                               std::span<const uint32_t> rows, JacobianMethod* method) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()),
                                            static_cast<Eigen::Index>(columns.size()));
  std::vector<char> is_state(m.slot_count(), 0);
  for (uint32_t s : m.state_slots()) is_state[s] = 1;
  is_state[m.time_slot()] = 1;
  const std::vector<char> block_parameter = block_parameter_slots(m);

  // States and time: the continuous tapes alone. Parameters and free
  // inputs: the per-run tape first; a parameter that reaches a block's
  // parameter, directly or through the per-run tape, is differenced.
  std::vector<size_t> dynamic, constant;
  for (size_t j = 0; j < columns.size(); ++j)
    (is_state[columns[j]] ? dynamic : constant).push_back(j);

  TapeJacobian engine(m);
  std::vector<size_t> differenced;
  std::vector<std::string> differenced_names;
  bool tape_ad = false;
  auto by_ad = [&](const std::vector<size_t>& which, TapeJacobian::Tapes tapes) {
    if (which.empty()) return;
    std::vector<std::vector<uint32_t>> groups;
    for (size_t j : which) groups.push_back({columns[j]});
    Eigen::MatrixXd part;
    engine.directional(st.slots.data(), st.modes.data(), groups, rows, tapes, part);
    for (size_t k = 0; k < which.size(); ++k) J.col(static_cast<Eigen::Index>(which[k])) = part.col(static_cast<Eigen::Index>(k));
    tape_ad = true;
    for (int b : engine.differenced_blocks()) {
      const BlockInstance& bi = m.blocks()[static_cast<size_t>(b)];
      std::string name = "block " + m.systems()[static_cast<size_t>(bi.system)]->name;
      if (std::find(differenced_names.begin(), differenced_names.end(), name) == differenced_names.end())
        differenced_names.push_back(name);
    }
  };
  by_ad(dynamic, {.per_run = false, .rhs = true, .rest = true});

  if (!constant.empty()) {
    // Which parameters reach a block's parameter: a pass of the per-run tape.
    std::vector<size_t> through_tapes;
    std::vector<std::vector<uint32_t>> groups;
    for (size_t j : constant) groups.push_back({columns[j]});
    std::vector<uint32_t> param_slots;
    for (uint32_t s = 0; s < m.slot_count(); ++s)
      if (block_parameter[s]) param_slots.push_back(s);
    Eigen::MatrixXd reach;
    engine.directional(st.slots.data(), st.modes.data(), groups, param_slots,
                       {.per_run = true, .rhs = false, .rest = false}, reach);
    for (size_t k = 0; k < constant.size(); ++k) {
      const bool to_block = block_parameter[columns[constant[k]]] ||
                            (reach.rows() > 0 && reach.col(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff() > 0);
      (to_block ? differenced : through_tapes).push_back(constant[k]);
    }
    by_ad(through_tapes, {.per_run = true, .rhs = true, .rest = true});
    for (size_t j : differenced) {
      difference_column(m, st, columns[j], rows, J.col(static_cast<Eigen::Index>(j)));
      const std::span<const int> named = m.variables_in_slot(columns[j]);
      differenced_names.push_back(named.empty() ? "slot " + std::to_string(columns[j])
                                                : "parameter " + m.display_name(named.front()));
    }
  }
  if (method) {
    method->tape_ad = tape_ad;
    method->differenced = differenced_names;
  }
  return J;
}

}  // namespace clyde::interp
