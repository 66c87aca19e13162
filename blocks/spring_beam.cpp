#include "blocks/spring_beam.hpp"

#include <cmath>
#include <cstdlib>

#include "interpreter/system/parameter_range.hpp"

namespace clyde::blocks {

namespace {

// Section 5.4's steel beam: E = 200 GPa, I = h^3 b / 12 with h = 0.01 m,
// b = 0.02 m (printed rounded as 1.667e-9 m^4; the exact value gives the
// thesis's k = 1666 and 1111 N m, the rounded one 1667), rho = 1.56 kg/m,
// L = 0.6 m.
// The part count, fixed when the block is made.
const interp::Range kParts{.min = 1, .max = 4096, .integer = true};

constexpr double kE = 200e9, kI = 0.01 * 0.01 * 0.01 * 0.02 / 12, kRho = 1.56, kL = 0.6,
                 kGravity = 9.8;

}  // namespace

SpringBeamBlock::SpringBeamBlock(int n, SpringRule rule)
    : interp::Cloneable<SpringBeamBlock, ArmBlock>(spring_beam_chain(n, kE, kI, kRho, kL, kGravity, rule, 0), false, false),
      n_(n),
      rule_(rule) {
  // The beam's constants must be positive for its parts to have length,
  // mass and stiffness; the framework checks them before update_chain().
  e_ = declare_parameter({.name = "E", .unit = "Pa", .value = kE, .above = 0, .doc = "Young's modulus"});
  i_ = declare_parameter({.name = "I", .unit = "m^4", .value = kI, .above = 0,
                          .doc = "second moment of area"});
  rho_ = declare_parameter({.name = "rho", .unit = "kg/m", .value = kRho, .above = 0,
                            .doc = "mass per unit length"});
  l_ = declare_parameter({.name = "L", .unit = "m", .value = kL, .above = 0, .doc = "length"});
  g_ = declare_parameter({.name = "g", .unit = "m/s^2", .value = kGravity,
                          .doc = "gravity, along -y of the base"});
  eta_ = declare_parameter({.name = "eta", .unit = "s", .value = 0, .min = 0,
                            .doc = "the material's retardation time: each spring's damper is eta k"});
  k_ = declare_auxiliary({.name = "k", .unit = "N m/rad", .doc = "spring stiffness (eq. 4-38/4-38a)"});
  omega1_ = declare_auxiliary({.name = "omega1", .unit = "rad/s",
                               .doc = "first eigenfrequency linearised about the straight pose"});
}

std::string SpringBeamBlock::update_chain(interp::BlockValues& v) {
  const double E = v.get(e_), I = v.get(i_), rho = v.get(rho_), L = v.get(l_), g = v.get(g_),
               eta = v.get(eta_);
  chain_ = spring_beam_chain(n_, E, I, rho, L, g, rule_, eta);
  v.set(k_, spring_stiffness(n_, E, I, L, rule_));
  v.set(omega1_, first_eigenfrequency(chain_));
  return "";
}

std::unique_ptr<interp::Block> SpringBeamBlock::make(const std::vector<std::string>& args,
                                                     std::string& error) {
  int n = 2;
  SpringRule rule = SpringRule::Eq4_38;
  for (const std::string& a : args) {
    if (a == "a" || a == "4-38a") {
      rule = SpringRule::Eq4_38a;
    } else if (a == "4-38") {
      rule = SpringRule::Eq4_38;
    } else {
      char* end = nullptr;
      const double v = std::strtod(a.c_str(), &end);
      if (a.empty() || *end) {
        error = "expected the number of parts n or 'a' (eq. 4-38a), not '" + a + "'";
        return nullptr;
      }
      if (auto problem = interp::check_range("n", kParts, v)) {
        error = *problem;
        return nullptr;
      }
      n = static_cast<int>(v);
    }
  }
  return std::make_unique<SpringBeamBlock>(n, rule);
}

}  // namespace clyde::blocks
