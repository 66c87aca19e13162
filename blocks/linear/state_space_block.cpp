#include "blocks/linear/state_space_block.hpp"

namespace clyde::blocks {

namespace {

std::string numbered(const char* stem, Eigen::Index i, Eigen::Index count) {
  return count == 1 ? std::string(stem) : stem + std::to_string(i + 1);
}

std::string size_of(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

}  // namespace

std::string state_space_problem(const interp::StateSpace& ss) {
  const Eigen::Index n = ss.A.rows();
  if (ss.A.cols() != n) return "A must be square, not " + size_of(ss.A);
  if (ss.B.rows() != n) return "B needs a row per state (" + std::to_string(n) + "), not " + size_of(ss.B);
  if (ss.C.cols() != n) return "C needs a column per state (" + std::to_string(n) + "), not " + size_of(ss.C);
  if (ss.B.cols() < 1) return "B needs at least one column (an input)";
  if (ss.C.rows() < 1) return "C needs at least one row (an output)";
  if (ss.D.rows() != ss.C.rows() || ss.D.cols() != ss.B.cols())
    return "D needs a row per output and a column per input (" + std::to_string(ss.C.rows()) + " x " +
           std::to_string(ss.B.cols()) + "), not " + size_of(ss.D);
  for (const Eigen::MatrixXd* M : {&ss.A, &ss.B, &ss.C, &ss.D})
    if (!M->allFinite()) return "the matrices must be finite";
  return "";
}

StateSpaceBlock::StateSpaceBlock(interp::StateSpace ss) : ss_(std::move(ss)) {
  const Eigen::Index n = ss_.A.rows(), m = ss_.B.cols(), p = ss_.C.rows();
  for (Eigen::Index j = 0; j < m; ++j)
    u_.push_back(declare_input({.name = numbered("u", j, m), .value = 0,
                                .doc = "input " + std::to_string(j + 1)}));
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::string name = "x" + std::to_string(k + 1);
    x_.push_back(declare_state({.name = name, .doc = "state " + std::to_string(k + 1),
                                .derivative = "d" + name, .output = false}));
    dx_.push_back(derivative_of(x_.back()));
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    std::vector<int> through;  // the inputs D passes straight to this output
    for (Eigen::Index j = 0; j < m; ++j)
      if (ss_.D(i, j) != 0) through.push_back(u_[static_cast<size_t>(j)]);
    y_.push_back(declare_output({.name = numbered("y", i, p), .doc = "output " + std::to_string(i + 1),
                                 .depends_on = interp::on_inputs(through)}));
  }
  if (n > 0) derivatives_unit_ = declare_unit(dx_);
  for (int y : y_) output_unit_.push_back(declare_unit({y}));
}

void StateSpaceBlock::evaluate(int unit, interp::BlockValues& v) {
  const Eigen::Index n = ss_.A.rows(), m = ss_.B.cols();
  Eigen::VectorXd x(n), u(m);
  for (Eigen::Index k = 0; k < n; ++k) x(k) = v.get(x_[static_cast<size_t>(k)]);
  for (Eigen::Index j = 0; j < m; ++j) u(j) = v.get(u_[static_cast<size_t>(j)]);
  if (unit == derivatives_unit_) {
    const Eigen::VectorXd dx = ss_.A * x + ss_.B * u;
    for (Eigen::Index k = 0; k < n; ++k) v.set(dx_[static_cast<size_t>(k)], dx(k));
    return;
  }
  for (size_t i = 0; i < output_unit_.size(); ++i)
    if (output_unit_[i] == unit) {
      const auto r = static_cast<Eigen::Index>(i);
      // Only the inputs D passes through are read (the others may not be
      // computed yet in this unit's place in the order).
      double y = ss_.C.row(r).dot(x);
      for (Eigen::Index j = 0; j < m; ++j)
        if (ss_.D(r, j) != 0) y += ss_.D(r, j) * u(j);
      v.set(y_[i], y);
    }
}

bool StateSpaceBlock::jacobian(int unit, interp::BlockValues&, Eigen::MatrixXd& d) {
  const Eigen::Index n = ss_.A.rows(), m = ss_.B.cols();
  // Row r of the unit's writes is row `row` of [A B] or [C D].
  const auto fill = [&](Eigen::Index r, const Eigen::MatrixXd& X, const Eigen::MatrixXd& U,
                        Eigen::Index row) {
    for (Eigen::Index l = 0; l < n; ++l) d(r, x_[static_cast<size_t>(l)]) = X(row, l);
    for (Eigen::Index j = 0; j < m; ++j) d(r, u_[static_cast<size_t>(j)]) = U(row, j);
  };
  if (unit == derivatives_unit_) {
    for (Eigen::Index k = 0; k < n; ++k) fill(k, ss_.A, ss_.B, k);
    return true;
  }
  for (size_t i = 0; i < output_unit_.size(); ++i)
    if (output_unit_[i] == unit) {
      fill(0, ss_.C, ss_.D, static_cast<Eigen::Index>(i));
      return true;
    }
  return false;
}

}  // namespace clyde::blocks
