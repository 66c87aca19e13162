// The `beam_ritz` block: thesis section 4.4's flexible one-link arm by the
// Ritz-Kantorovitch method (ritz_model.hpp), nonlinear, as a continuous
// system driven by the hub torque.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blocks/beam/ritz_model.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks {

// Variables, for the order n fixed when loaded (`syst beam_ritz(6)`):
//   input       tau (hub torque)
//   states      theta, q2..qn, thetad, qd2..qdn (the hub; the beam's
//               coordinates, m: y = sum q_k (x/L)^k)
//   outputs     ytip = y(L), thetatip = theta + y(L)/L (no feedthrough)
//   parameters  EI, rho, L, I0, m, g (gravity along -Y0)
//   auxiliaries omega1 (first flexible eigenfrequency at rest) and condD
//               (the condition number of D at rest), set at the start.
class BeamRitzBlock final : public interp::Cloneable<BeamRitzBlock> {
 public:
  explicit BeamRitzBlock(int n);
  static std::unique_ptr<interp::Block> make(const std::vector<std::string>& args,
                                             std::string& error);

  void evaluate(int unit, interp::BlockValues& values) override;
  // Exact: the outputs are linear in the states, and z'' is differentiated
  // by RitzModel::acceleration_jacobian.
  bool jacobian(int unit, interp::BlockValues& values, Eigen::MatrixXd& d) override;
  // The model of the last start (for tests); empty before one.
  const std::optional<beam::RitzModel>& model() const { return model_; }

 protected:
  std::string on_start(interp::BlockValues& values) override;

 private:
  int n_;
  std::optional<beam::RitzModel> model_;
  int ei_, rho_, l_, i0_, m_, g_, tau_;
  std::vector<int> z_, zd_;  // theta then the q's; their velocities
  int ytip_, thetatip_, omega1_, cond_;
  int output_unit_, dynamics_unit_;
  Eigen::VectorXd pos_, vel_, acc_;
  Eigen::MatrixXd jac_;  // dz''/d(z, z', tau)
};

// Its entry in the block registry.
interp::BlockType beam_ritz_type();

}  // namespace clyde::blocks
