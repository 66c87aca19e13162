#include "blocks/beam/beam_ritz.hpp"

#include <algorithm>
#include <cmath>

#include "blocks/beam/block_arguments.hpp"

namespace clyde::blocks {

namespace {

// The order n. D's condition number grows about 35-fold an order (the
// moments nu_(k+l) form a Hilbert-like matrix): 1.7e8 at n = 6, 2.4e14 at
// n = 10, 8e15 (1/epsilon) at n = 11, and at n = 12 D is no longer
// positive definite in double precision; the first frequency reaches
// rounding at n = 10 (docs/blocks.md, tests/blocks/beam_ritz_test.cpp).
const interp::Range kOrders{.min = 2, .max = 10, .integer = true};

// Section 4.2's beam: EI = 50, L = rho = 1, no hub inertia, no tip mass.
constexpr beam::RitzBeam kDefaults{};

}  // namespace

BeamRitzBlock::BeamRitzBlock(int n) : n_(n), pos_(n), vel_(n), acc_(n), jac_(n, 2 * n + 1) {
  tau_ = declare_input({.name = "tau", .unit = "N m", .value = 0, .doc = "torque at the hub"});
  // Positions first, then velocities: z = (theta, q2..qn), z' after it.
  z_.push_back(declare_state({.name = "theta", .unit = "rad", .doc = "hub angle",
                              .derivative = "dtheta"}));
  for (int k = 2; k <= n; ++k) {
    const std::string s = std::to_string(k);
    z_.push_back(declare_state({.name = "q" + s, .unit = "m",
                                .doc = "coefficient of (x/L)^k in the deflection y",
                                .derivative = "dq" + s}));
  }
  zd_.push_back(declare_state({.name = "thetad", .unit = "rad/s", .doc = "hub angular velocity",
                               .derivative = "dthetad"}));
  for (int k = 2; k <= n; ++k) {
    const std::string s = std::to_string(k);
    zd_.push_back(declare_state({.name = "qd" + s, .unit = "m/s", .doc = "rate of q_k",
                                 .derivative = "dqd" + s}));
  }
  ytip_ = declare_output({.name = "ytip", .unit = "m",
                          .doc = "tip deflection y(L), across the hub's axis",
                          .depends_on = interp::no_inputs()});
  thetatip_ = declare_output({.name = "thetatip", .unit = "rad", .doc = "tip angle theta + y(L)/L",
                              .depends_on = interp::no_inputs()});
  ei_ = declare_parameter({.name = "EI", .unit = "N m^2", .value = kDefaults.EI, .above = 0,
                           .doc = "flexural rigidity"});
  rho_ = declare_parameter({.name = "rho", .unit = "kg/m", .value = kDefaults.rho, .above = 0,
                            .doc = "mass per unit length"});
  l_ = declare_parameter({.name = "L", .unit = "m", .value = kDefaults.L, .above = 0,
                          .doc = "length"});
  i0_ = declare_parameter({.name = "I0", .unit = "kg m^2", .value = kDefaults.I0, .min = 0,
                           .doc = "hub inertia"});
  m_ = declare_parameter({.name = "m", .unit = "kg", .value = kDefaults.m, .min = 0,
                          .doc = "tip mass"});
  g_ = declare_parameter({.name = "g", .unit = "m/s^2", .value = kDefaults.g,
                          .doc = "gravity along -Y0 (theta = 0 horizontal); 0: a horizontal plane"});
  omega1_ = declare_auxiliary({.name = "omega1", .unit = "rad/s",
                               .doc = "first flexible eigenfrequency, linearised at rest"});
  cond_ = declare_auxiliary({.name = "condD", .doc = "condition number of D at rest (2-norm)"});
  output_unit_ = declare_unit({ytip_, thetatip_});
  std::vector<int> dynamics;
  for (int i = 0; i < n; ++i) dynamics.insert(dynamics.end(), {derivative_of(z_[i]), derivative_of(zd_[i])});
  dynamics_unit_ = declare_unit(dynamics);
}

std::string BeamRitzBlock::on_start(interp::BlockValues& v) {
  model_.emplace(n_, beam::RitzBeam{.EI = v.get(ei_), .rho = v.get(rho_), .L = v.get(l_),
                                    .I0 = v.get(i0_), .m = v.get(m_), .g = v.get(g_)});
  const Eigen::MatrixXd d = model_->mass_matrix(Eigen::VectorXd::Zero(n_));
  const Eigen::VectorXd inertia = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d).eigenvalues();
  v.set(cond_, inertia(n_ - 1) / inertia(0));
  // The hub's rigid mode comes first (frequency 0): omega1 is the next.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(model_->stiffness_at_rest(), d);
  v.set(omega1_, std::sqrt(std::max(modes.eigenvalues()(1), 0.0)));
  return "";
}

void BeamRitzBlock::evaluate(int unit, interp::BlockValues& v) {
  for (int i = 0; i < n_; ++i) pos_(i) = v.get(z_[i]);
  if (unit == output_unit_) {
    const double y = beam::RitzModel::tip_deflection(pos_);
    v.set(ytip_, y);
    v.set(thetatip_, pos_(0) + y / model_->beam().L);
    return;
  }
  for (int i = 0; i < n_; ++i) vel_(i) = v.get(zd_[i]);
  model_->accelerations(pos_, vel_, v.get(tau_), acc_);
  for (int i = 0; i < n_; ++i) {
    v.set(derivative_of(z_[i]), vel_(i));
    v.set(derivative_of(zd_[i]), acc_(i));
  }
}

bool BeamRitzBlock::jacobian(int unit, interp::BlockValues& v, Eigen::MatrixXd& d) {
  // Rows follow the unit's writes: (ytip, thetatip), or (z_i', z_i'') for
  // each coordinate i, as the constructor declared them.
  if (unit == output_unit_) {
    d(1, z_[0]) = 1;
    for (int k = 1; k < n_; ++k) {
      d(0, z_[k]) = 1;
      d(1, z_[k]) = 1 / model_->beam().L;
    }
    return true;
  }
  for (int i = 0; i < n_; ++i) {
    pos_(i) = v.get(z_[i]);
    vel_(i) = v.get(zd_[i]);
  }
  model_->acceleration_jacobian(pos_, vel_, v.get(tau_), acc_, jac_);
  for (int i = 0; i < n_; ++i) {
    d(2 * i, zd_[i]) = 1;
    for (int j = 0; j < n_; ++j) {
      d(2 * i + 1, z_[j]) = jac_(i, j);
      d(2 * i + 1, zd_[j]) = jac_(i, n_ + j);
    }
    d(2 * i + 1, tau_) = jac_(i, 2 * n_);
  }
  return true;
}

std::unique_ptr<interp::Block> BeamRitzBlock::make(const std::vector<std::string>& args,
                                                   std::string& error) {
  int n = 6;  // the thesis's order
  if (args.size() > 1) {
    error = "beam_ritz takes one argument, the order n";
    return nullptr;
  }
  if (!args.empty() && !beam::read_count(args[0], "n", kOrders, "the order n", n, error)) return nullptr;
  return std::make_unique<BeamRitzBlock>(n);
}

interp::BlockType beam_ritz_type() {
  return {.name = "beam_ritz",
          .summary = "a flexible one-link arm, Ritz-Kantorovitch polynomials x^2..x^n, "
                     "nonlinear (thesis 4.4)",
          .make = &BeamRitzBlock::make,
          .arguments = "[n]: the highest power, an integer >= 2 and <= 10 (default 6)"};
}

}  // namespace clyde::blocks
