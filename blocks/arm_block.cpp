#include "blocks/arm_block.hpp"

#include <cmath>

#include "blocks/arm/dh_table.hpp"
#include "blocks/arm/thesis.hpp"

namespace clyde::blocks {

using interp::BlockVarKind;
using interp::BlockVariable;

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
  auto param = [&](std::string name, double v, std::string unit, std::string doc) {
    return add({std::move(name), BlockVarKind::Parameter, v, true, std::move(unit), std::move(doc),
                -1, false});
  };
  auto output = [&](std::string name, std::string unit, std::string doc) {
    return add({std::move(name), BlockVarKind::Output, 0, false, std::move(unit), std::move(doc),
                -1, false});
  };
  for (int i = 0; i < n; ++i) {
    const arm::Link& l = chain_.links[i];
    const bool rev = l.joint == arm::Link::Joint::Revolute;
    const std::string k = std::to_string(i + 1);
    const std::string pos = rev ? "rad" : "m";
    Joint j;
    j.tau = add({"tau" + k, BlockVarKind::Input, 0, true, rev ? "N m" : "N",
                 "torque (force) driving joint " + k, -1, false});
    j.q = add_state("q" + k, 0, pos, "position of joint " + k, "dq" + k);
    j.dq = variables()[j.q].paired;
    j.qd = add_state("qd" + k, 0, pos + "/s", "velocity of joint " + k, "dqd" + k);
    j.dqd = variables()[j.qd].paired;
    j.qdd = output("qdd" + k, pos + "/s^2", "acceleration of joint " + k);
    if (joint_parameters_) {
      j.mass = param("m" + k, l.mass, "kg", "mass of link " + k + " (its inertia scales with it)");
      j.friction = param("b" + k, l.friction, rev ? "N m s" : "N s", "viscous friction of joint " + k);
      j.spring = param("k" + k, l.spring, rev ? "N m" : "N/m", "spring of joint " + k);
      j.rest = param("r" + k, l.rest, pos, "rest position of joint " + k + "'s spring");
      j.damper = param("c" + k, l.damper, rev ? "N m s" : "N s", "damper of joint " + k + "'s spring");
    }
    joints_.push_back(j);
  }
  if (joint_parameters_) {
    gx_ = param("gx", chain_.gravity.x(), "m/s^2", "gravity, base x");
    gy_ = param("gy", chain_.gravity.y(), "m/s^2", "gravity, base y");
    gz_ = param("gz", chain_.gravity.z(), "m/s^2", "gravity, base z");
    end_mass_ = param("me", chain_.end_mass, "kg", "point mass at the end point");
  }
  ex_ = output("ex", "m", "end point, base x");
  ey_ = output("ey", "m", "end point, base y");
  ez_ = output("ez", "m", "end point, base z");
  if (with_mq_) {
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < n; ++c)
        m_.push_back(add({"M_" + std::to_string(i + 1) + "_" + std::to_string(c + 1),
                          BlockVarKind::Auxiliary, 0, false, "", "mass matrix entry (eq. 2-14)", -1,
                          false}));
    for (int i = 0; i < n; ++i)
      // Q_i, not Qi: names are case-insensitive and qi is joint i's position.
      q_bias_.push_back(add({"Q_" + std::to_string(i + 1), BlockVarKind::Auxiliary, 0, false, "",
                             "centrifugal, Coriolis, gravity and joint terms (eq. 2-14)", -1, false}));
  }

  // Unit 0: the end point, from the positions alone (no feedthrough).
  std::vector<int> reads, writes = {ex_, ey_, ez_};
  for (const Joint& j : joints_) reads.push_back(j.q);
  add_unit(reads, writes);
  // Unit 1: accelerations, from the torques too.
  reads.clear();
  writes.clear();
  for (const Joint& j : joints_) {
    reads.insert(reads.end(), {j.q, j.qd, j.tau});
    writes.insert(writes.end(), {j.qdd, j.dq, j.dqd});
  }
  writes.insert(writes.end(), m_.begin(), m_.end());
  writes.insert(writes.end(), q_bias_.begin(), q_bias_.end());
  add_unit(reads, writes);

  q_.resize(n);
  qd_.resize(n);
  tau_.resize(n);
  qdd_.resize(n);
  bias_.resize(n);
  mass_matrix_.resize(n, n);
}

std::string ArmBlock::start(interp::BlockValues& v) {
  if (std::string e = update_chain(v); !e.empty()) return e;
  return arm::check(chain_);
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
  for (int i = 0; i < n; ++i) q_(i) = v.get(joints_[i].q);
  if (unit == 0) {
    const Eigen::Vector3d e = arm::end_position(chain_, ws_, q_);
    v.set(ex_, e.x());
    v.set(ey_, e.y());
    v.set(ez_, e.z());
    return;
  }
  for (int i = 0; i < n; ++i) {
    qd_(i) = v.get(joints_[i].qd);
    tau_(i) = v.get(joints_[i].tau);
  }
  try {
    arm::forward_dynamics(chain_, ws_, q_, qd_, tau_, qdd_);
  } catch (const std::domain_error&) {
    // A joint that moves no inertia has no acceleration: the solver is told
    // by the non-finite value and reports it.
    qdd_.setConstant(std::nan(""));
  }
  for (int i = 0; i < n; ++i) {
    v.set(joints_[i].qdd, qdd_(i));
    v.set(joints_[i].dq, qd_(i));
    v.set(joints_[i].dqd, qdd_(i));
  }
  if (with_mq_) {
    arm::mass_matrix(chain_, ws_, q_, mass_matrix_);
    arm::bias(chain_, ws_, q_, qd_, bias_);
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < n; ++c) v.set(m_[i * n + c], mass_matrix_(i, c));
      v.set(q_bias_[i], bias_(i));
    }
  }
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
