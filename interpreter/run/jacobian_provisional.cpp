// A provisional model_jacobian (run/jacobian.hpp) by central differences of
// the whole model, so that linear analysis can be built and tested before
// the automatic differentiation of the tapes (run/jacobian.cpp) replaces it.
#include <cmath>
#include <limits>
#include <unordered_set>

#include "interpreter/run/jacobian.hpp"
#include "interpreter/run/model_ode.hpp"

namespace clyde::interp {

std::string JacobianMethod::description() const {
  std::string out = tape_ad ? "automatic differentiation of the tapes" : "";
  if (differenced.empty()) return out;
  out += (out.empty() ? "central differences for " : "; central differences for ");
  for (size_t i = 0; i < differenced.size(); ++i) out += (i ? ", " : "") + differenced[i];
  return out;
}

Eigen::MatrixXd model_jacobian(const Model& m, RunState& st, std::span<const uint32_t> columns,
                               std::span<const uint32_t> rows, JacobianMethod* method) {
  std::unordered_set<uint32_t> moving(m.state_slots().begin(), m.state_slots().end());
  moving.insert(m.time_slot());
  const RunState base = st;
  Eigen::VectorXd up(static_cast<Eigen::Index>(rows.size())), down(up.size());
  // The values of `rows` with slot `column` at `value`: a parameter or free
  // input changes what the per-run tape and the blocks' start() derive, so
  // those run again first.
  auto evaluate = [&](uint32_t column, double value, Eigen::VectorXd& out) {
    RunState s = base;
    s.slots[column] = value;
    if (!moving.count(column)) start_run(m, s);
    run(m.rhs(), s.slots.data(), s.modes.data());
    run(m.rest(), s.slots.data(), s.modes.data());
    for (size_t i = 0; i < rows.size(); ++i) out(static_cast<Eigen::Index>(i)) = s.slots[rows[i]];
  };
  // h ~ eps^(1/3) balances the truncation error (h^2) against rounding
  // (eps / h) of a central difference.
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd J(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns.size()));
  for (size_t j = 0; j < columns.size(); ++j) {
    const double x = base.slots[columns[j]];
    const double h = step * std::max(1.0, std::abs(x));
    const double hi = x + h, lo = x - h;  // the steps as represented
    evaluate(columns[j], hi, up);
    evaluate(columns[j], lo, down);
    J.col(static_cast<Eigen::Index>(j)) = (up - down) / (hi - lo);
  }
  st = base;
  if (method) {
    method->tape_ad = false;
    method->differenced = {"the whole model"};
  }
  return J;
}

}  // namespace clyde::interp
