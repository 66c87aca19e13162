#include "blocks/beam/beam_block_base.hpp"

#include "blocks/beam/block_arguments.hpp"
#include "interpreter/system/parameter_range.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::blocks::beam {

LinearBeamBlock::LinearBeamBlock() {
  // Thesis section 4.2.2's beam: L = rho = 1, I0 = m = 0, EI = 50.
  ei_ = declare_parameter({.name = "EI", .unit = "N m^2", .value = 50, .above = 0,
                           .doc = "bending stiffness"});
  rho_ = declare_parameter({.name = "rho", .unit = "kg/m", .value = 1, .above = 0,
                            .doc = "mass per unit length"});
  l_ = declare_parameter({.name = "L", .unit = "m", .value = 1, .above = 0, .doc = "length"});
  i0_ = declare_parameter({.name = "I0", .unit = "kg m^2", .value = 0, .min = 0,
                           .doc = "hub inertia"});
  m_ = declare_parameter({.name = "m", .unit = "kg", .value = 0, .min = 0, .doc = "tip mass"});
  a_ = declare_parameter({.name = "a", .unit = "m", .value = 0, .min = 0,
                          .doc = "0: tau at the hub; 0 < a <= L: the force tau/a normal to the beam at x = a "
                                 "(Fig. 4.23)"});
  tau_ = declare_input({.name = "tau", .unit = "N m", .value = 0,
                        .doc = "hub torque (with a > 0: the force's moment F a about the hinge)"});
  // theta comes first: an output of beam_exact, a state of beam_modal
  // (their constructors declare it); then y(L) and the tip angle, named as
  // beam_ritz and beam_springs name them.
  outputs_.push_back(-1);
  outputs_.push_back(declare_output({.name = "ytip", .unit = "m",
                                     .doc = "tip deflection y(L), from the hub's rotating axis",
                                     .depends_on = interp::no_inputs()}));
  outputs_.push_back(declare_output({.name = "thetatip", .unit = "rad",
                                     .doc = "tip angle theta + y(L)/L",
                                     .depends_on = interp::no_inputs()}));
}

void LinearBeamBlock::finish() {
  std::vector<int> written;
  for (int v : outputs_)
    if (variables()[static_cast<size_t>(v)].kind == interp::BlockVarKind::Output) written.push_back(v);
  // At rest until the first start() sets the realisation.
  const Eigen::Index n = static_cast<Eigen::Index>(states_.size());
  set_realisation(Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(3, n));
  output_unit_ = declare_unit(written);
  std::vector<int> derivatives;
  for (int s : states_) derivatives.push_back(derivative_of(s));
  declare_unit(derivatives);
}

std::string LinearBeamBlock::read(interp::BlockValues& v, BeamParameters& p) const {
  p = {.EI = v.get(ei_), .rho = v.get(rho_), .L = v.get(l_), .I0 = v.get(i0_), .m = v.get(m_),
       .a = v.get(a_)};
  if (p.a > p.L)
    return "a (the force's distance from the hinge) must be <= L = " + interp::format_number(p.L) +
           ", not " + interp::format_number(p.a);
  return "";
}

void LinearBeamBlock::set_realisation(Eigen::MatrixXd A, Eigen::VectorXd B, Eigen::MatrixXd C) {
  A_ = std::move(A);
  B_ = std::move(B);
  C_ = std::move(C);
  x_.resize(A_.rows());
  y_.resize(A_.rows());
}

void LinearBeamBlock::evaluate(int unit, interp::BlockValues& v) {
  for (size_t i = 0; i < states_.size(); ++i) x_(static_cast<Eigen::Index>(i)) = v.get(states_[i]);
  if (unit == output_unit_) {
    const Eigen::Vector3d out = C_ * x_;
    for (int i = 0; i < 3; ++i)
      if (variables()[static_cast<size_t>(outputs_[static_cast<size_t>(i)])].kind ==
          interp::BlockVarKind::Output)
        v.set(outputs_[static_cast<size_t>(i)], out(i));
    return;
  }
  y_.noalias() = A_ * x_;
  y_ += B_ * v.get(tau_);
  for (size_t i = 0; i < states_.size(); ++i)
    v.set(derivative_of(states_[i]), y_(static_cast<Eigen::Index>(i)));
}

bool LinearBeamBlock::jacobian(int unit, interp::BlockValues&, Eigen::MatrixXd& d) {
  const Eigen::Index n = static_cast<Eigen::Index>(states_.size());
  if (unit == output_unit_) {
    // Row r is the r-th of theta, ytip, thetatip that is an output (theta
    // may be a state instead).
    Eigen::Index r = 0;
    for (size_t i = 0; i < outputs_.size(); ++i) {
      if (variables()[static_cast<size_t>(outputs_[i])].kind != interp::BlockVarKind::Output) continue;
      for (Eigen::Index l = 0; l < n; ++l) d(r, states_[static_cast<size_t>(l)]) = C_(static_cast<Eigen::Index>(i), l);
      ++r;
    }
    return true;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index l = 0; l < n; ++l) d(k, states_[static_cast<size_t>(l)]) = A_(k, l);
    d(k, tau_) = B_(k);
  }
  return true;
}

bool parse_modes(const std::vector<std::string>& args, int fallback, int& modes, std::string& error) {
  static const interp::Range kModes{.min = 1, .max = 200, .integer = true};
  modes = fallback;
  if (args.size() > 1) {
    error = "expected one argument, the number of modes";
    return false;
  }
  return args.empty() || read_count(args[0], "N", kModes, "the number of modes", modes, error);
}

}  // namespace clyde::blocks::beam
