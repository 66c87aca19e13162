// The `beam_springs` block: thesis section 4.5's flexible one-link arm as n
// rigid parts joined by n springs (spring_chain.hpp, the chain `springbeam`
// uses too), clamped to a hub that the input torque turns.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/arm/dynamics.hpp"
#include "blocks/beam/spring_chain.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks {

// How the springs' stiffness is chosen, fixed when loaded:
// `beam_springs(8)` eq. 4-38, `beam_springs(8,a)` eq. 4-38a,
// `beam_springs(8,k)` the parameter k.
enum class StiffnessRule { Eq4_38, Eq4_38a, Given };

// Variables:
//   input       tau (hub torque)
//   states      theta, phi1..phin, thetad, phid1..phidn (the hub; the
//               springs' angles, phi1 at the hub)
//   outputs     ytip (the tip's distance from the hub's axis, exact),
//               thetatip (eq. 4-39: theta + sum (n-i+1)/n phi_i); no
//               feedthrough
//   parameters  EI, rho, L, I0, m, g (along -y: theta = 0 horizontal), eta
//               (each spring's damper is eta k); k with the rule Given
//   auxiliaries omega1 (first flexible eigenfrequency, linearised about the
//               straight pose), k unless given; set at the start.
class BeamSpringsBlock final : public interp::Cloneable<BeamSpringsBlock> {
 public:
  BeamSpringsBlock(int n, StiffnessRule rule);
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args,
                                             std::string& error);

  void evaluate(int unit, interp::BlockValues& values) override;
  // Exact: the chain's forward dynamics by arm::forward_dynamics_jacobian,
  // the tip's deflection and angle in closed form.
  bool jacobian(int unit, interp::BlockValues& values, Eigen::MatrixXd& d) override;
  // The chain of the last start (of the defaults before one).
  const arm::Chain& chain() const { return chain_; }

 protected:
  std::string on_start(interp::BlockValues& values) override;

 private:
  int n_;
  StiffnessRule rule_;
  arm::Chain chain_;
  arm::Workspace ws_;
  int ei_, rho_, l_, i0_, m_, g_, eta_, k_, tau_;
  std::vector<int> q_, qd_;  // theta then the phi's; their velocities
  int ytip_, thetatip_, omega1_;
  int output_unit_, dynamics_unit_;
  Eigen::VectorXd pos_, vel_, torque_, acc_;
  Eigen::MatrixXd jac_;  // dqdd/d(q, qd, tau), sized at the first jacobian()
};

interp::BlockType beam_springs_type();

}  // namespace clyde::blocks
