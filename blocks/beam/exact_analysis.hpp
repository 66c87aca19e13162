// beam_exact's answers to linear analysis (interpreter/system/
// analytic_response.hpp) from the exact transfer functions: poles from the
// frequency equation, zeros by root-finding on both axes, and the modal
// expansion through the residues at the poles.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "blocks/beam/beam_parameters.hpp"
#include "blocks/beam/exact_response.hpp"
#include "interpreter/system/analytic_response.hpp"

namespace clyde::blocks::beam {

// The channels, in the order of outputs(): hub angle, tip deflection, tip angle.
enum class Channel { Theta = 0, Deflection = 1, TipAngle = 2 };
Complex channel_value(const Channels& c, Channel which);

// The flexible modes' frequencies omega_k (rad/s), the first `count`: the
// roots of hub_beam_tip, the same for the hub torque and the forced beam.
std::vector<double> flexible_frequencies(const BeamParameters& p, int count);

// The first `count` zeros of one channel, smallest magnitude first, as
// +-pairs: on the imaginary axis (sign changes of x G(j omega) times the
// frequency function, which removes the poles) and on the real axis (sign
// changes of s^2 G(s), where G has no pole but the rigid body's); G is a
// real function of s^2 on both. For the forced beam (a > 0), whose
// deflection can vanish off the axes, also off_axis_zeros in the open
// quadrant, each as four entries (s, conj s, -conj s, -s).
std::vector<Complex> channel_zeros(const BeamParameters& p, Channel which, int count);

// The residue of a channel in s^2 at the pole s^2 = -omega^2, that is
// lim (s^2 + omega^2) G(s): the trapezoid rule on a circle of radius
// `radius` around j omega (32 points; exact to rounding when no other pole
// lies within 4 radii: the error falls as (radius / distance)^32).
// All three channels' residues, in the order of Channel, from one solve a point.
std::array<double, 3> residues(const BeamParameters& p, double omega, double radius);
inline double residue(const BeamParameters& p, Channel which, double omega, double radius) {
  return residues(p, omega, radius)[static_cast<size_t>(which)];
}

// The modal expansion G(s) = c0/(I_t s^2) + sum_k R_k/(s^2 + omega_k^2) with
// `modes` flexible modes: states (q0, q0', q1, q1', ...), q0'' = tau/I_t,
// qk'' = -omega_k^2 qk + tau; outputs (theta, y(L), tip angle).
interp::StateSpace modal_state_space(const BeamParameters& p, int modes);

class ExactAnalysis final : public interp::AnalyticResponse {
 public:
  ExactAnalysis(int input, std::vector<int> outputs) : input_(input), outputs_(std::move(outputs)) {}
  void set(const BeamParameters& p) { p_ = p; }
  const BeamParameters& parameters() const { return p_; }

  std::vector<int> inputs() const override { return {input_}; }
  std::vector<int> outputs() const override { return outputs_; }
  std::complex<double> response(int output, int input, std::complex<double> s) const override;
  std::vector<std::complex<double>> poles(int count) const override;
  std::vector<std::complex<double>> zeros(int output, int input, int count) const override;
  interp::StateSpace modal_realisation(int modes) const override;
  std::string realisation_description(int modes) const override;

 private:
  BeamParameters p_;
  int input_;
  std::vector<int> outputs_;
};

}  // namespace clyde::blocks::beam
