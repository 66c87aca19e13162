// The DC motor of thesis eq. 6-1 simulated open loop from sampled drive
// data, as the thesis's Figs. 6.4-6.9 compare an identified model with the
// measurement:
//   a0 y'' + a1 y' + a2 y = u - F,
// F = f1 turning forwards, -f2 backwards, and the drive u - a2 y itself
// while stuck (zero speed, drive inside [-f2, f1]). The physics of
// blocks/motor's dcmotor, written independently: between samples u is held
// (constant, or linear to the next sample) and within one friction mode the
// equation is linear with a polynomial drive, so each stretch is the exact
// matrix exponential of the augmented system, and every change of mode (the
// speed reaching zero, breakaway when the drive leaves the band) is located
// to full precision between the samples.
#pragma once

#include <string>
#include <vector>

#include "interpreter/ident/dcmotor_structure.hpp"
#include "interpreter/ident/state_variable_filter.hpp"

namespace clyde::interp {

struct MotorParameters {
  double a0 = 0, a1 = 0, a2 = 0, f1 = 0, f2 = 0;
};

struct MotorTrajectory {
  std::vector<double> y, w;  // angle and speed at every sample time
  std::vector<int> mode;     // 1 forwards, 0 stuck, -1 backwards, at every sample (after its decision)
  std::vector<double> switch_times;  // every change of mode, in order
};

// "" when the parameters describe a motor: a0 > 0, a band -f2 <= f1, all
// finite (a1 and a2 may have any sign: an estimate is what it is).
std::string motor_parameters_problem(const MotorParameters& p);

// t non-decreasing (an interval of length 0 changes nothing), u of the same
// length, the motor at y0, w0 at t[0]: at zero speed it starts stuck unless
// the drive is beyond the band. Throws std::invalid_argument when
// motor_parameters_problem is not "" or the sizes differ.
MotorTrajectory simulate_dcmotor(const MotorParameters& p, const std::vector<double>& t,
                                 const std::vector<double>& u, Hold hold, double y0, double w0);

// The thesis's comparison (Figs. 6.4-6.9): the fitted model driven open
// loop by the data's u, held as the fit held it, from the data's first
// angle and speed (the speed signal's first sample, else the slope at t_0
// of the parabola through the first three samples, which is 0 for a motor
// starting at rest: its angle is flat there), beside the measured y.
struct OpenLoopComparison {
  std::vector<double> y_model, y_error;  // y_error = y - y_model
  double y0 = 0, w0 = 0;
  double rms_error = 0, max_error = 0, t_max_error = 0;
  MotorTrajectory trajectory;
};

OpenLoopComparison open_loop_comparison(const MotorData& d, const MotorParameters& p, Hold input_hold);

}  // namespace clyde::interp
