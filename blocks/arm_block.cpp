#include "blocks/arm_block.hpp"

#include <cmath>

#include "blocks/arm/dh_table.hpp"
#include "blocks/arm/dynamics_jacobian.hpp"
#include "blocks/arm/thesis.hpp"

namespace clyde::blocks {

namespace {

constexpr double kG = 9.8;

// Section 3.3.3's arm (uniform thin rods m = 5, 1, 0.5 kg; l = 0.3, 0.5,
// 0.4 m; G = 9.8): what `syst arm` gives without a table.
arm::Chain default_chain() {
  const double m1 = 5, m2 = 1, m3 = 0.5, l1 = 0.3, l2 = 0.5, l3 = 0.4;
  return arm::thesis_three_link(m1, m2, m3, l1, l2, l3, kG, m1 * l1 * l1 / 12, 0,
                                m1 * l1 * l1 / 12, 0, m2 * l2 * l2 / 12, m2 * l2 * l2 / 12, 0,
                                m3 * l3 * l3 / 12, m3 * l3 * l3 / 12);
}

}  // namespace

ArmBlock::ArmBlock(arm::Chain chain, bool with_mq, bool joint_parameters)
    : chain_(chain), ws_(chain_), table_(std::move(chain)), joint_parameters_(joint_parameters),
      with_mq_(with_mq) {
  const int n = chain_.joints();
  for (int i = 0; i < n; ++i) {
    const arm::Link& l = chain_.links[i];
    const bool rev = l.joint == arm::Link::Joint::Revolute;
    const std::string k = std::to_string(i + 1);
    const std::string pos = rev ? "rad" : "m";
    Joint j;
    j.tau = declare_input({.name = "tau" + k, .unit = rev ? "N m" : "N", .value = 0,
                           .doc = "torque (force) driving joint " + k});
    j.q = declare_state({.name = "q" + k, .unit = pos, .doc = "position of joint " + k,
                         .derivative = "dq" + k});
    j.dq = derivative_of(j.q);
    j.qd = declare_state({.name = "qd" + k, .unit = pos + "/s", .doc = "velocity of joint " + k,
                          .derivative = "dqd" + k});
    j.dqd = derivative_of(j.qd);
    // Every torque moves every joint (M^-1 couples them): qdd depends on all inputs.
    j.qdd = declare_output({.name = "qdd" + k, .unit = pos + "/s^2",
                            .doc = "acceleration of joint " + k});
    if (joint_parameters_) {
      // The joint terms may not be negative (arm::check_link says so of a table's).
      j.mass = declare_parameter({.name = "m" + k, .unit = "kg", .value = l.mass, .min = 0,
                                  .doc = "mass of link " + k + " (its inertia scales with it)"});
      j.friction = declare_parameter({.name = "b" + k, .unit = rev ? "N m s" : "N s",
                                      .value = l.friction, .min = 0,
                                      .doc = "viscous friction of joint " + k + " (eq. 2-12)"});
      j.spring = declare_parameter({.name = "k" + k, .unit = rev ? "N m/rad" : "N/m",
                                    .value = l.spring, .min = 0, .doc = "spring of joint " + k});
      j.rest = declare_parameter({.name = "r" + k, .unit = pos, .value = l.rest,
                                  .doc = "rest position of joint " + k + "'s spring"});
      j.damper = declare_parameter({.name = "c" + k, .unit = rev ? "N m s" : "N s",
                                    .value = l.damper, .min = 0,
                                    .doc = "damper of joint " + k + "'s spring"});
    }
    joints_.push_back(j);
  }
  if (joint_parameters_) {
    gx_ = declare_parameter({.name = "gx", .unit = "m/s^2", .value = chain_.gravity.x(),
                             .doc = "gravity, base x"});
    gy_ = declare_parameter({.name = "gy", .unit = "m/s^2", .value = chain_.gravity.y(),
                             .doc = "gravity, base y"});
    gz_ = declare_parameter({.name = "gz", .unit = "m/s^2", .value = chain_.gravity.z(),
                             .doc = "gravity, base z"});
    end_mass_ = declare_parameter({.name = "me", .unit = "kg", .value = chain_.end_mass, .min = 0,
                                   .doc = "point mass at the end point"});
  }
  // The end point follows from the positions alone: no feedthrough, so it
  // may feed a controller whose torques drive the arm.
  for (const char* axis : {"x", "y", "z"})
    end_.push_back(declare_output({.name = std::string("e") + axis, .unit = "m",
                                   .doc = std::string("end point, base ") + axis,
                                   .depends_on = interp::no_inputs()}));
  if (with_mq_) {
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < n; ++c)
        m_.push_back(declare_auxiliary({.name = "M_" + std::to_string(i + 1) + "_" + std::to_string(c + 1),
                                        .doc = "mass matrix entry (eq. 2-14)",
                                        .depends_on = interp::no_inputs()}));
    for (int i = 0; i < n; ++i)
      // Q_i, not Qi: names are case-insensitive and qi is joint i's position.
      q_bias_.push_back(declare_auxiliary(
          {.name = "Q_" + std::to_string(i + 1),
           .doc = "centrifugal, Coriolis, gravity and joint terms (eq. 2-14)",
           .depends_on = interp::no_inputs()}));
  }

  end_unit_ = declare_unit(end_);
  std::vector<int> dynamics;
  for (const Joint& j : joints_) dynamics.insert(dynamics.end(), {j.qdd, j.dq, j.dqd});
  dynamics_unit_ = declare_unit(dynamics);
  // M and Q in a unit of their own: no derivative reads them, so the model
  // computes them at store points (and for whatever reads them), not in
  // every right-hand side (O(n^2) against the dynamics' O(n)).
  if (with_mq_) {
    std::vector<int> mq(m_);
    mq.insert(mq.end(), q_bias_.begin(), q_bias_.end());
    mq_unit_ = declare_unit(mq);
  }

  arm::prepare_dynamics(chain_, ws_);  // on_start prepares again for each run's parameters
  q_.resize(n);
  qd_.resize(n);
  tau_.resize(n);
  qdd_.resize(n);
  bias_.resize(n);
  mass_matrix_.resize(n, n);
}

std::string ArmBlock::on_start(interp::BlockValues& v) {
  if (std::string e = update_chain(v); !e.empty()) return e;
  if (std::string e = arm::check(chain_); !e.empty()) return e;
  // The chain stays as it is for the run: derive its constants once.
  arm::prepare_dynamics(chain_, ws_);
  return "";
}

std::string ArmBlock::update_chain(interp::BlockValues& v) {
  chain_ = table_;
  for (size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    arm::Link& l = chain_.links[i];
    const double mass = v.get(j.mass);
    if (table_.links[i].mass > 0) l.inertia *= mass / table_.links[i].mass;
    l.mass = mass;
    l.friction = v.get(j.friction);
    l.spring = v.get(j.spring);
    l.rest = v.get(j.rest);
    l.damper = v.get(j.damper);
  }
  chain_.gravity = {v.get(gx_), v.get(gy_), v.get(gz_)};
  chain_.end_mass = v.get(end_mass_);
  return "";
}

void ArmBlock::evaluate(int unit, interp::BlockValues& v) {
  const int n = static_cast<int>(joints_.size());
  if (unit != dynamics_unit_)
    for (int i = 0; i < n; ++i) q_(i) = v.get(joints_[i].q);
  if (unit == end_unit_) {
    const Eigen::Vector3d e = arm::end_position(chain_, ws_, q_);
    for (int a = 0; a < 3; ++a) v.set(end_[a], e(a));
    return;
  }
  if (unit == mq_unit_) {
    for (int i = 0; i < n; ++i) qd_(i) = v.get(joints_[i].qd);
    arm::mass_matrix(chain_, ws_, q_, mass_matrix_);
    arm::bias(chain_, ws_, q_, qd_, bias_);
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < n; ++c) v.set(m_[i * n + c], mass_matrix_(i, c));
      v.set(q_bias_[i], bias_(i));
    }
    return;
  }
  for (int i = 0; i < n; ++i) {  // one pass over the joints' slots
    const Joint& j = joints_[i];
    q_(i) = v.get(j.q);
    qd_(i) = v.get(j.qd);
    tau_(i) = v.get(j.tau);
  }
  try {
    arm::forward_dynamics_prepared(chain_, ws_, q_, qd_, tau_, qdd_);
  } catch (const std::domain_error&) {
    // A joint that moves no inertia has no acceleration: the solver is told
    // by the non-finite value and reports it.
    qdd_.setConstant(std::nan(""));
  }
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints_[i];
    v.set(j.qdd, qdd_(i));
    v.set(j.dq, qd_(i));
    v.set(j.dqd, qdd_(i));
  }
}

bool ArmBlock::jacobian(int unit, interp::BlockValues& v, Eigen::MatrixXd& d) {
  const int n = static_cast<int>(joints_.size());
  if (unit != end_unit_ && unit != dynamics_unit_) return false;
  for (int i = 0; i < n; ++i) q_(i) = v.get(joints_[i].q);
  if (unit == end_unit_) {
    jac_.resize(3, n);
    arm::end_position_jacobian(chain_, q_, jac_);
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < n; ++i) d(a, joints_[i].q) = jac_(a, i);
    return true;
  }
  for (int i = 0; i < n; ++i) {
    qd_(i) = v.get(joints_[i].qd);
    tau_(i) = v.get(joints_[i].tau);
  }
  jac_.resize(n, 3 * n);
  try {
    arm::forward_dynamics_prepared(chain_, ws_, q_, qd_, tau_, qdd_);
    arm::forward_dynamics_jacobian(chain_, ws_, q_, qd_, qdd_, jac_);
  } catch (const std::domain_error&) {
    jac_.setConstant(std::nan(""));  // as evaluate(): the solver reports it
  }
  // Rows: (qdd_i, q_i', qd_i') for each joint, as the constructor declared them.
  for (int i = 0; i < n; ++i) {
    d(3 * i + 1, joints_[i].qd) = 1;
    for (int j = 0; j < n; ++j) {
      const int vars[3] = {joints_[j].q, joints_[j].qd, joints_[j].tau};
      for (int k = 0; k < 3; ++k) {
        d(3 * i, vars[k]) = jac_(i, k * n + j);
        d(3 * i + 2, vars[k]) = jac_(i, k * n + j);
      }
    }
  }
  return true;
}

std::unique_ptr<interp::Block> ArmBlock::make(const std::vector<std::string>& args,
                                              std::string& error) {
  bool with_mq = false;
  std::optional<arm::Chain> chain;
  for (const std::string& a : args) {
    if (a == "mq") {
      with_mq = true;
      continue;
    }
    if (chain) {
      error = "give one table file ('" + a + "' is a second one); arguments: [FILE] [mq]";
      return nullptr;
    }
    arm::DhTable t = arm::read_dh_table(a);
    if (!t.ok()) {
      error.clear();
      for (const std::string& e : t.errors) error += (error.empty() ? "" : "\n") + e;
      return nullptr;
    }
    chain = std::move(t.chain);
  }
  arm::Chain c = chain ? std::move(*chain) : default_chain();
  if (c.links.empty()) {
    error = "the table has no joints";
    return nullptr;
  }
  if (std::string problem = arm::check(c); !problem.empty()) {
    error = problem;
    return nullptr;
  }
  return std::make_unique<ArmBlock>(std::move(c), with_mq);
}

}  // namespace clyde::blocks
