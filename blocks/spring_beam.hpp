// Thesis chapter 5's flexible link clamped to the base: the `springbeam`
// block over the spring chain of blocks/beam/spring_chain.hpp (shared with
// `beam_springs`, the same beam on a free hub).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/arm_block.hpp"
#include "blocks/beam/spring_chain.hpp"

namespace clyde::blocks {

// The `springbeam` block: an arm block whose parts follow from the beam's
// E, I, rho, L, g and eta (parameters; eta, default 0, is the material's
// Kelvin-Voigt damping: every spring gets the damper eta k) and the part
// count n (fixed when loaded: `syst springbeam(4)`, `syst springbeam(2,a)`
// for eq. 4-38a). It adds the auxiliary variables k (the spring stiffness)
// and omega1 (the linearised first eigenfrequency, rad/s), both set at the
// start of a run.
class SpringBeamBlock final : public interp::Cloneable<SpringBeamBlock, ArmBlock> {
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
