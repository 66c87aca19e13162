#include "blocks/beam/beam_modal_block.hpp"

#include <Eigen/Dense>

#include "blocks/beam/cantilever_modes.hpp"

namespace clyde::blocks::beam {

BeamModalBlock::BeamModalBlock(int modes) : modes_(modes) {
  // Positions first, then rates: (theta, q1..qN, theta', q1'..qN').
  outputs_[0] = declare_state({.name = "theta", .unit = "rad", .doc = "hub angle",
                               .derivative = "dtheta"});
  states_.push_back(outputs_[0]);
  for (int k = 1; k <= modes; ++k)
    states_.push_back(declare_state({.name = "q" + std::to_string(k),
                                     .doc = "principal coordinate of cantilever mode k (eq. 4-21)",
                                     .derivative = "dq" + std::to_string(k), .output = false}));
  states_.push_back(declare_state({.name = "thetad", .unit = "rad/s", .doc = "hub angular velocity",
                                   .derivative = "dthetad", .output = false}));
  for (int k = 1; k <= modes; ++k)
    states_.push_back(declare_state({.name = "qd" + std::to_string(k), .unit = "1/s",
                                     .doc = "rate of principal coordinate k",
                                     .derivative = "dqd" + std::to_string(k), .output = false}));
  finish();
}

std::string BeamModalBlock::on_start(interp::BlockValues& values) {
  BeamParameters p;
  if (std::string problem = read(values, p); !problem.empty()) return problem;
  const ModalModel mm = modal_model(p, modes_);
  const int n = modes_ + 1;
  // M q'' + K q = b tau as x' = A x + B tau with x = (q, q').
  const Eigen::LDLT<Eigen::MatrixXd> mass(mm.mass);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n), C = Eigen::MatrixXd::Zero(3, 2 * n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -mass.solve(mm.stiffness);
  B.tail(n) = mass.solve(mm.input);
  C.leftCols(n) = mm.outputs;
  set_realisation(std::move(A), std::move(B), std::move(C));
  return "";
}

std::unique_ptr<interp::Block> BeamModalBlock::make(const std::vector<std::string>& args,
                                                    std::string& error) {
  int modes = 0;
  if (!parse_modes(args, 8, modes, error)) return nullptr;
  return std::make_unique<BeamModalBlock>(modes);
}

}  // namespace clyde::blocks::beam
