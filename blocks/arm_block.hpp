// The `arm` block: any serial chain from a Denavit-Hartenberg table (or the
// thesis three-link arm by default) as a continuous system whose inputs are
// joint torques and whose states are joint positions and velocities.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/arm/chain.hpp"
#include "blocks/arm/dynamics.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks {

// Variables, for joints i = 1..n:
//   inputs     tau_i (torque or force, default 0)
//   states     q_i, qd_i (outputs; derivatives dq_i, dqd_i)
//   outputs    qdd_i; ex ey ez, the end point in base coordinates
//   parameters m_i (mass; the link's inertia scales with it), b_i (viscous
//              friction), k_i (spring), r_i (the spring's rest position),
//              c_i (the spring's damper), gx gy gz (gravity), me (end mass);
//              none of m, b, k, c, me may be negative
//   with `mq`: auxiliaries M_i_j and Q_i (eq. 2-14), named with underscores
//              (M_1_2, Q_1) since names are case-insensitive and q1 is taken.
// The end point depends on the states only; qdd on the torques too. Three
// units: the end point, the dynamics (qdd and the derivatives), and M and
// Q, which only store points and what reads them need.
class ArmBlock : public interp::Cloneable<ArmBlock> {
 public:
  // `with_mq` adds M and Q as auxiliary variables. Without
  // `joint_parameters` the links keep the chain's values and a subclass sets
  // them in update_chain().
  ArmBlock(arm::Chain chain, bool with_mq, bool joint_parameters = true);

  std::string on_start(interp::BlockValues& values) override;
  void evaluate(int unit, interp::BlockValues& values) override;
  // Exact for the end point and the dynamics (arm/dynamics_jacobian.hpp);
  // M and Q (with `mq`, computed at store points only) are differenced.
  bool jacobian(int unit, interp::BlockValues& values, Eigen::MatrixXd& d) override;

  const arm::Chain& chain() const { return chain_; }

  // The block's `syst` arguments: an optional table file, and `mq`.
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args,
                                             std::string& error);

 protected:
  // Brings chain_ up to this run's parameters (the joint parameters by
  // default); returns "" or an error.
  virtual std::string update_chain(interp::BlockValues& values);
  arm::Chain chain_;  // with this run's parameters
  arm::Workspace ws_;

 private:
  struct Joint {
    int tau = -1, q = -1, qd = -1, dq = -1, dqd = -1, qdd = -1;
    int mass = -1, friction = -1, spring = -1, rest = -1, damper = -1;  // joint parameters
  };

  arm::Chain table_;  // as read; masses and inertias scale from it
  std::vector<Joint> joints_;
  bool joint_parameters_;
  int gx_ = -1, gy_ = -1, gz_ = -1, end_mass_ = -1;
  std::vector<int> end_;  // ex ey ez
  int end_unit_ = -1, dynamics_unit_ = -1, mq_unit_ = -1;  // mq_unit_ only with mq
  bool with_mq_;
  std::vector<int> m_, q_bias_;  // M_i_j (row-major) and Q_i, when with_mq_
  Eigen::VectorXd q_, qd_, tau_, qdd_, bias_;
  Eigen::MatrixXd mass_matrix_;
  Eigen::MatrixXd jac_;  // dqdd/d(q, qd, tau) or dend/dq, sized when first asked
};

}  // namespace clyde::blocks
