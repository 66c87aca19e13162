// What beam_exact and beam_modal share as blocks: the parameters of
// Fig. 4.1 (and a, Fig. 4.23's force position), the hub torque input, the
// three outputs and a linear state-space body x' = A x + B tau, y = C x.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "blocks/beam/beam_parameters.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks::beam {

class LinearBeamBlock : public interp::Block {
 public:
  void evaluate(int unit, interp::BlockValues& values) override;
  // Exact: the rows of [A B] and of C.
  bool jacobian(int unit, interp::BlockValues& values, Eigen::MatrixXd& d) override;

 protected:
  // Declares the parameters, tau and the outputs ytip and thetatip; the
  // derived class then declares theta (outputs_[0], an output or a state),
  // its states (in the order of A's columns) and calls finish().
  LinearBeamBlock();
  void finish();
  // The parameters as set, or why they make no beam (a beyond the tip).
  std::string read(interp::BlockValues& values, BeamParameters& p) const;
  void set_realisation(Eigen::MatrixXd A, Eigen::VectorXd B, Eigen::MatrixXd C);

  int tau_ = -1;
  std::vector<int> outputs_, states_;  // outputs_: theta, ytip, thetatip (C's rows)

 private:
  int ei_, rho_, l_, i0_, m_, a_;
  int output_unit_ = -1;
  Eigen::MatrixXd A_, C_;
  Eigen::VectorXd B_, x_, y_;
};

// The modes argument of beam_exact(N) and beam_modal(N): an integer from 1
// to 200, `fallback` when none is given.
bool parse_modes(const std::vector<std::string>& args, int fallback, int& modes, std::string& error);

}  // namespace clyde::blocks::beam
