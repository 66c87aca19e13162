// Thesis chapters 4.5 and 5: a flexible link as n equal rigid parts joined
// by n torsional springs, the first at the clamp, with the stiffness of
// eq. 4-38 (k = (n+1) EI/L) or eq. 4-38a (k = n EI/L).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "blocks/arm_block.hpp"

namespace clyde::blocks {

enum class SpringRule { Eq4_38, Eq4_38a };

// The chain of the beam lying along base x, joints about base z, gravity g
// along -y: part length L/n, mass rho L/n each (a thin rod: inertia
// m (L/n)^2 / 12 about its centre), every joint a spring of stiffness k
// with a damper eta k.
arm::Chain spring_beam_chain(int n, double E, double I, double rho, double L, double g,
                             SpringRule rule, double eta = 0);

// The stiffness of eq. 4-38 or 4-38a.
double spring_stiffness(int n, double E, double I, double L, SpringRule rule);

// The chain linearised about the straight pose (all q = 0, at rest):
// M q'' + C q' + K q = 0, with M the mass matrix, C the joints' friction and
// dampers, K the springs plus the gradient of the gravity torques there.
struct StraightPose {
  Eigen::MatrixXd mass, damping, stiffness;
};
StraightPose linearise(const arm::Chain& chain);

// The chain's first natural frequency (rad/s) linearised about the straight
// pose, without damping: the smallest root of det(K - w^2 M) = 0.
double first_eigenfrequency(const arm::Chain& chain);

// The `springbeam` block: an arm block whose parts follow from the beam's
// E, I, rho, L, g and eta (parameters; eta, default 0, is the material's
// Kelvin-Voigt damping: every spring gets the damper eta k) and the part
// count n (fixed when loaded: `syst springbeam(4)`, `syst springbeam(2,a)`
// for eq. 4-38a). It adds the auxiliary variables k (the spring stiffness)
// and omega1 (the linearised first eigenfrequency, rad/s), both set at the
// start of a run.
class SpringBeamBlock final : public ArmBlock {
 public:
  SpringBeamBlock(int n, SpringRule rule);
  // The `syst` arguments: n (an integer from 1 to 4096, default 2), then `a`
  // or `4-38a` for eq. 4-38a (`4-38`, the default, for eq. 4-38).
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args,
                                             std::string& error);

 protected:
  std::string update_chain(interp::BlockValues& values) override;

 private:
  int n_;
  SpringRule rule_;
  int e_, i_, rho_, l_, g_, eta_, k_, omega1_;
};

}  // namespace clyde::blocks
