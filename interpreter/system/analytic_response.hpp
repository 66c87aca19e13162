// What a block whose input-output behaviour is known in closed form (a
// transfer function G(s), possibly transcendental, as the exact beam's)
// offers linear analysis, so that `bode`, `poles`, `zeros`, `step` and
// `impulse` answer from G itself rather than from a truncated model.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clyde::interp {

// x' = A x + B u, y = C x + D u between some inputs and outputs.
struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
};

// Valid for the parameter values of the block's last start(): the analysis
// starts the block (Block::start) before it asks.
class AnalyticResponse {
 public:
  virtual ~AnalyticResponse() = default;

  // Block variable indices of the inputs (columns of G) and outputs (rows).
  virtual std::vector<int> inputs() const = 0;
  virtual std::vector<int> outputs() const = 0;

  // G(s)(output, input); indices into inputs() and outputs().
  virtual std::complex<double> response(int output, int input, std::complex<double> s) const = 0;

  // The first `count` poles (zeros of channel output/input), smallest
  // magnitude first, a complex pair as two entries, each to full double
  // precision; repeated ones (the rigid body's double pole at 0) repeated.
  virtual std::vector<std::complex<double>> poles(int count) const = 0;
  virtual std::vector<std::complex<double>> zeros(int output, int input, int count) const = 0;

  // A finite realisation by the first `modes` modes (what `step` and
  // `impulse` use, saying how many), with inputs() and outputs() as its
  // columns and rows.
  virtual StateSpace modal_realisation(int modes) const = 0;
  // How that realisation is made, for the report: "modal expansion, 20 modes".
  virtual std::string realisation_description(int modes) const = 0;
};

}  // namespace clyde::interp
