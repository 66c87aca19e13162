#include "blocks/beam/beam_springs.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "blocks/arm/dynamics_jacobian.hpp"
#include "blocks/beam/block_arguments.hpp"

namespace clyde::blocks {

namespace {

// As springbeam: parts from 1 to 4096.
const interp::Range kParts{.min = 1, .max = 4096, .integer = true};

// Section 4.2's beam (EI = 50, L = rho = 1), as beam_ritz, on a hub of
// I0 = 0.1 kg m^2 (0.3 of the beam's inertia about it): the hub needs some,
// since the first spring joins it to the beam. Without, the hub's angle is
// no state (the spring passes the torque on as it comes) and the model is
// the n-part chain whose first joint is free, n - 1 springs: the limit
// I0 -> 0, and the thesis's "seven springs" of Figs. 4.21-4.22 with n = 8.
constexpr double kEI = 50, kRho = 1, kL = 1, kI0 = 0.1;

double stiffness(int n, double EI, double L, StiffnessRule rule) {
  // spring_stiffness takes E and I apart; EI as E with I = 1 is the same number.
  return spring_stiffness(n, EI, 1, L, rule == StiffnessRule::Eq4_38a ? SpringRule::Eq4_38a
                                                                      : SpringRule::Eq4_38);
}

}  // namespace

BeamSpringsBlock::BeamSpringsBlock(int n, StiffnessRule rule)
    : n_(n), rule_(rule),
      chain_(spring_chain({.n = n, .rho = kRho, .L = kL, .k = stiffness(n, kEI, kL, rule),
                           .hub_inertia = kI0})),
      ws_(chain_), pos_(n + 1), vel_(n + 1), torque_(Eigen::VectorXd::Zero(n + 1)), acc_(n + 1) {
  tau_ = declare_input({.name = "tau", .unit = "N m", .value = 0, .doc = "torque at the hub"});
  // Positions first, then velocities: the chain's q = (theta, phi1..phin).
  q_.push_back(declare_state({.name = "theta", .unit = "rad", .doc = "hub angle",
                              .derivative = "dtheta"}));
  for (int i = 1; i <= n; ++i) {
    const std::string s = std::to_string(i);
    q_.push_back(declare_state({.name = "phi" + s, .unit = "rad",
                                .doc = "angle of spring i (the first at the hub)",
                                .derivative = "dphi" + s}));
  }
  qd_.push_back(declare_state({.name = "thetad", .unit = "rad/s", .doc = "hub angular velocity",
                               .derivative = "dthetad"}));
  for (int i = 1; i <= n; ++i) {
    const std::string s = std::to_string(i);
    qd_.push_back(declare_state({.name = "phid" + s, .unit = "rad/s",
                                 .doc = "angular velocity of spring i", .derivative = "dphid" + s}));
  }
  ytip_ = declare_output({.name = "ytip", .unit = "m",
                          .doc = "tip deflection: the free end's distance from the hub's axis",
                          .depends_on = interp::no_inputs()});
  thetatip_ = declare_output({.name = "thetatip", .unit = "rad",
                              .doc = "tip angle of eq. 4-39: theta + sum (n-i+1)/n phi_i",
                              .depends_on = interp::no_inputs()});
  ei_ = declare_parameter({.name = "EI", .unit = "N m^2", .value = kEI, .above = 0,
                           .doc = "flexural rigidity"});
  rho_ = declare_parameter({.name = "rho", .unit = "kg/m", .value = kRho, .above = 0,
                            .doc = "mass per unit length"});
  l_ = declare_parameter({.name = "L", .unit = "m", .value = kL, .above = 0, .doc = "length"});
  i0_ = declare_parameter({.name = "I0", .unit = "kg m^2", .value = kI0, .above = 0,
                           .doc = "hub inertia (> 0: the first spring joins hub and beam)"});
  m_ = declare_parameter({.name = "m", .unit = "kg", .value = 0, .min = 0, .doc = "tip mass"});
  g_ = declare_parameter({.name = "g", .unit = "m/s^2", .value = 0,
                          .doc = "gravity along -y (theta = 0 horizontal); 0: a horizontal plane"});
  eta_ = declare_parameter({.name = "eta", .unit = "s", .value = 0, .min = 0,
                            .doc = "the material's retardation time: each spring's damper is eta k"});
  if (rule == StiffnessRule::Given)
    k_ = declare_parameter({.name = "k", .unit = "N m/rad", .value = stiffness(n, kEI, kL, rule),
                            .above = 0, .doc = "spring stiffness (default: eq. 4-38's)"});
  else
    k_ = declare_auxiliary({.name = "k", .unit = "N m/rad",
                            .doc = std::string("spring stiffness (eq. ") +
                                   (rule == StiffnessRule::Eq4_38 ? "4-38" : "4-38a") + ")"});
  omega1_ = declare_auxiliary({.name = "omega1", .unit = "rad/s",
                               .doc = "first flexible eigenfrequency about the straight pose"});
  output_unit_ = declare_unit({ytip_, thetatip_});
  std::vector<int> dynamics;
  for (int i = 0; i <= n; ++i) dynamics.insert(dynamics.end(), {derivative_of(q_[i]), derivative_of(qd_[i])});
  dynamics_unit_ = declare_unit(dynamics);
}

std::string BeamSpringsBlock::on_start(interp::BlockValues& v) {
  const double EI = v.get(ei_), L = v.get(l_);
  const double k = rule_ == StiffnessRule::Given ? v.get(k_) : stiffness(n_, EI, L, rule_);
  if (rule_ != StiffnessRule::Given) v.set(k_, k);
  chain_ = spring_chain({.n = n_, .rho = v.get(rho_), .L = L, .k = k, .g = v.get(g_),
                         .eta = v.get(eta_), .hub_inertia = v.get(i0_), .tip_mass = v.get(m_)});
  if (std::string e = arm::check(chain_); !e.empty()) return e;
  arm::prepare_dynamics(chain_, ws_);
  // The free hub's rigid mode comes first (frequency 0): omega1 is the next.
  v.set(omega1_, eigenfrequencies(chain_)(1));
  return "";
}

void BeamSpringsBlock::evaluate(int unit, interp::BlockValues& v) {
  for (int i = 0; i <= n_; ++i) pos_(i) = v.get(q_[i]);
  if (unit == output_unit_) {
    // The free end in the hub's frame: part i points along phi1 + ... + phi_i.
    const double part = chain_.links.back().a;
    double angle = 0, y = 0, weighted = 0;
    for (int i = 1; i <= n_; ++i) {
      angle += pos_(i);
      y += part * std::sin(angle);
      weighted += double(n_ - i + 1) / n_ * pos_(i);
    }
    v.set(ytip_, y);
    v.set(thetatip_, pos_(0) + weighted);
    return;
  }
  for (int i = 0; i <= n_; ++i) vel_(i) = v.get(qd_[i]);
  torque_(0) = v.get(tau_);
  try {
    arm::forward_dynamics_prepared(chain_, ws_, pos_, vel_, torque_, acc_);
  } catch (const std::domain_error&) {
    acc_.setConstant(std::nan(""));  // cannot happen with rho > 0; the solver would report it
  }
  for (int i = 0; i <= n_; ++i) {
    v.set(derivative_of(q_[i]), vel_(i));
    v.set(derivative_of(qd_[i]), acc_(i));
  }
}

bool BeamSpringsBlock::jacobian(int unit, interp::BlockValues& v, Eigen::MatrixXd& d) {
  for (int i = 0; i <= n_; ++i) pos_(i) = v.get(q_[i]);
  if (unit == output_unit_) {
    // ytip = sum_i part sin(phi1 + ... + phi_i): d/dphi_j sums the cosines
    // of the parts from j on. Rows: ytip, thetatip.
    const double part = chain_.links.back().a;
    std::vector<double> cosines(static_cast<size_t>(n_) + 1, 0.0);
    double angle = 0;
    for (int i = 1; i <= n_; ++i) {
      angle += pos_(i);
      cosines[static_cast<size_t>(i)] = std::cos(angle);
    }
    double from_here = 0;
    for (int j = n_; j >= 1; --j) {
      from_here += cosines[static_cast<size_t>(j)];
      d(0, q_[j]) = part * from_here;
      d(1, q_[j]) = double(n_ - j + 1) / n_;
    }
    d(1, q_[0]) = 1;
    return true;
  }
  const int joints = n_ + 1;
  for (int i = 0; i < joints; ++i) vel_(i) = v.get(qd_[i]);
  torque_(0) = v.get(tau_);
  jac_.resize(joints, 3 * joints);
  try {
    arm::forward_dynamics_prepared(chain_, ws_, pos_, vel_, torque_, acc_);
    arm::forward_dynamics_jacobian(chain_, ws_, pos_, vel_, acc_, jac_);
  } catch (const std::domain_error&) {
    jac_.setConstant(std::nan(""));  // as evaluate(): cannot happen with rho > 0
  }
  // Rows: (q_i', q_i'') for each joint, as the constructor declared them.
  for (int i = 0; i < joints; ++i) {
    d(2 * i, qd_[i]) = 1;
    for (int j = 0; j < joints; ++j) {
      d(2 * i + 1, q_[j]) = jac_(i, j);
      d(2 * i + 1, qd_[j]) = jac_(i, joints + j);
    }
    d(2 * i + 1, tau_) = jac_(i, 2 * joints);  // the hub's torque: column 0 of M^-1
  }
  return true;
}

std::unique_ptr<interp::Block> BeamSpringsBlock::make(const std::vector<std::string>& args,
                                                      std::string& error) {
  int n = 8;  // the thesis's MATLAB programme (appendix 3): eight springs
  StiffnessRule rule = StiffnessRule::Eq4_38;
  bool counted = false;
  for (const std::string& a : args) {
    if (a == "a" || a == "4-38a") {
      rule = StiffnessRule::Eq4_38a;
    } else if (a == "4-38") {
      rule = StiffnessRule::Eq4_38;
    } else if (a == "k") {
      rule = StiffnessRule::Given;
    } else if (counted) {
      error = "expected 'a' (eq. 4-38a), '4-38' or 'k' after the number of springs, not '" + a + "'";
      return nullptr;
    } else if (!beam::read_count(a, "n", kParts,
                                       "the number of springs n, 'a' (eq. 4-38a), '4-38' or 'k'", n,
                                       error)) {
      return nullptr;
    } else {
      counted = true;
    }
  }
  return std::make_unique<BeamSpringsBlock>(n, rule);
}

interp::BlockType beam_springs_type() {
  return {.name = "beam_springs",
          .summary = "a flexible one-link arm as n rigid parts joined by springs on a free hub "
                     "(thesis 4.5)",
          .make = &BeamSpringsBlock::make,
          .arguments = "[n] [a|k]: n springs, an integer >= 1 and <= 4096 (default 8); a for "
                       "k = n EI/L (eq. 4-38a), k to give k as a parameter, else "
                       "k = (n+1) EI/L (eq. 4-38)"};
}

}  // namespace clyde::blocks
