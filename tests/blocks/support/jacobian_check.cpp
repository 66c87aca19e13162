#include "tests/blocks/support/jacobian_check.hpp"

#include <algorithm>
#include <cmath>

namespace clyde::blocks::test {

using interp::BlockVarKind;

double worst_row_error(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& stencil) {
  double worst = 0;
  for (Eigen::Index r = 0; r < exact.rows(); ++r) {
    const double scale = stencil.row(r).cwiseAbs().maxCoeff();
    const double err = (exact.row(r) - stencil.row(r)).cwiseAbs().maxCoeff();
    worst = std::max(worst, err / (scale > 0 ? scale : 1.0));
  }
  return worst;
}

JacobianComparison compare_jacobian(BlockBench& bench) {
  interp::Block& block = bench.block();
  const auto& vars = block.variables();
  const Eigen::Index nv = static_cast<Eigen::Index>(vars.size());
  std::vector<double>& slots = bench.slots();
  JacobianComparison out;
  out.own = true;
  std::vector<Eigen::MatrixXd> exact, stencil;
  for (size_t u = 0; u < block.units().size(); ++u) {
    const std::vector<int>& writes = block.units()[u].writes;
    const Eigen::Index nw = static_cast<Eigen::Index>(writes.size());
    const std::vector<double> at = slots;
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(nw, nv);
    out.own = block.jacobian(static_cast<int>(u), bench.values(), d) && out.own;
    slots = at;
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(nw, nv);
    for (Eigen::Index v = 0; v < nv; ++v) {
      const BlockVarKind k = vars[static_cast<size_t>(v)].kind;
      if (k != BlockVarKind::State && k != BlockVarKind::Input) continue;
      const double x = at[static_cast<size_t>(v)], h = 2e-4 * std::max(std::fabs(x), 1.0);
      auto shifted = [&](double by) {
        slots = at;
        slots[static_cast<size_t>(v)] = x + by * h;
        block.evaluate(static_cast<int>(u), bench.values());
        Eigen::VectorXd w(nw);
        for (Eigen::Index i = 0; i < nw; ++i) w(i) = slots[static_cast<size_t>(writes[static_cast<size_t>(i)])];
        return w;
      };
      s.col(v) = (shifted(-2) - 8 * shifted(-1) + 8 * shifted(1) - shifted(2)) / (12 * h);
      // The other columns are not the solver's: the exact ones are
      // compared where the stencil has them.
    }
    slots = at;
    for (Eigen::Index v = 0; v < nv; ++v) {
      const BlockVarKind k = vars[static_cast<size_t>(v)].kind;
      if (k != BlockVarKind::State && k != BlockVarKind::Input) d.col(v).setZero();
    }
    exact.push_back(d);
    stencil.push_back(s);
  }
  Eigen::Index rows = 0;
  for (const auto& m : exact) rows += m.rows();
  out.exact.resize(rows, nv);
  out.stencil.resize(rows, nv);
  Eigen::Index r = 0;
  for (size_t u = 0; u < exact.size(); ++u) {
    out.exact.middleRows(r, exact[u].rows()) = exact[u];
    out.stencil.middleRows(r, exact[u].rows()) = stencil[u];
    r += exact[u].rows();
  }
  out.worst = worst_row_error(out.exact, out.stencil);
  return out;
}

}  // namespace clyde::blocks::test
