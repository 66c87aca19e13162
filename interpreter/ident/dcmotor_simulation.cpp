#include "interpreter/ident/dcmotor_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <Eigen/Dense>
#include <boost/math/tools/toms748_solve.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {

namespace {

constexpr int kForwards = 1, kStuck = 0, kBackwards = -1;
// Changes of mode within one sample interval before the simulation gives
// up: a real motor changes a few times at most (stop, then break away).
constexpr int kMaxSwitchesPerInterval = 64;

// The motor's state and derivatives at one instant of a stretch.
struct Point {
  double tau = 0, y = 0, w = 0;
  double acceleration = 0, jerk = 0;  // w', w''
};

// The motor's matrix exponential: within a moving mode x = (y, w) obeys
// x' = A x + (c + sigma tau) e2 with c = (u0 - F)/a0 and sigma = slope/a0,
// so z = (y, w, c, sigma, sigma tau) obeys z' = M z with M fixed by a0, a1
// and a2 alone, and z(tau) = e^{M tau} z(0), exact. The exponential of the
// last length asked for is kept: almost every stretch is a whole sample
// interval, and sampled data have one interval length (to rounding).
class MotorExponential {
 public:
  using Matrix5 = Eigen::Matrix<double, 5, 5>;
  explicit MotorExponential(const MotorParameters& p) {
    M_.setZero();
    M_(0, 1) = 1;
    M_(1, 0) = -p.a2 / p.a0;
    M_(1, 1) = -p.a1 / p.a0;
    M_(1, 2) = 1;
    M_(1, 4) = 1;
    M_(4, 3) = 1;
  }
  const Matrix5& at(double tau) const {
    // Sample intervals k h - (k-1) h differ by rounding; 1e-13 of an
    // interval moves the state by far less than the data's digits.
    if (std::abs(tau - tau_) > 1e-13 * tau) {
      E_ = (M_ * tau).exp();
      tau_ = tau;
    }
    return E_;
  }

 private:
  Matrix5 M_;
  mutable Matrix5 E_;
  mutable double tau_ = -1;
};

// One stretch in a moving mode from tau = 0, from rest or moving: the
// drive's excess over the friction at the start, e0 = u0 - a2 y0 - F, and
// the drive's slope fixed. The excess is given rather than u0 so that a
// breakaway at the band's edge starts with w' = 0 exactly, not a rounding
// error of either sign.
class Stretch {
 public:
  Stretch(const MotorParameters& p, const MotorExponential& whole, double y0, double w0, double excess0,
          double slope)
      : p_(p), whole_(whole), y0_(y0), excess0_(excess0), slope_(slope) {
    z0_ << y0, w0, (excess0 + p.a2 * y0) / p.a0, slope / p.a0, 0;
  }

  Point at(double tau) const {
    Point q;
    q.tau = tau;
    if (tau == 0) {
      q.y = z0_(0);
      q.w = z0_(1);
    } else {
      // Inside a stretch (root finding) a fresh exponential; the whole
      // interval's is kept by `whole_`.
      const Eigen::Matrix<double, 5, 1> z = tau == whole_length_ ? whole_.at(tau) * z0_ : exp_at(tau) * z0_;
      q.y = z(0);
      q.w = z(1);
    }
    // eq. 6-1 and its derivative: a0 w' = u - F - a1 w - a2 y,
    // a0 w'' = u' - a1 w' - a2 w.
    q.acceleration = (excess0_ + slope_ * tau - p_.a2 * (q.y - y0_) - p_.a1 * q.w) / p_.a0;
    q.jerk = (slope_ - p_.a1 * q.acceleration - p_.a2 * q.w) / p_.a0;
    return q;
  }
  void set_whole_length(double length) { whole_length_ = length; }

 private:
  MotorExponential::Matrix5 exp_at(double tau) const {
    MotorExponential scratch(p_);
    return scratch.at(tau);
  }

  MotorParameters p_;
  const MotorExponential& whole_;
  double y0_, excess0_, slope_;
  double whole_length_ = -1;
  Eigen::Matrix<double, 5, 1> z0_;
};

int sign(double v) { return (v > 0) - (v < 0); }

// The root of one of a Point's functions strictly inside (a, b), where it
// changes sign, to full precision.
template <class F>
Point root_between(const Stretch& s, const Point& a, const Point& b, F value) {
  const auto f = [&](double tau) { return value(s.at(tau)); };
  boost::math::tools::eps_tolerance<double> tol(std::numeric_limits<double>::digits - 1);
  std::uintmax_t iterations = 200;
  const auto bracket = boost::math::tools::toms748_solve(f, a.tau, b.tau, value(a), value(b), tol, iterations);
  return s.at(0.5 * (bracket.first + bracket.second));
}

// Splits [a, b] at the sign change of `value` inside, if any: between two
// points where a function has at most one zero.
template <class F>
void split_at_sign_change(const Stretch& s, const Point& a, const Point& b, F value, std::vector<Point>& out) {
  if (sign(value(a)) * sign(value(b)) < 0) out.push_back(root_between(s, a, b, value));
  out.push_back(b);
}

// The first instant in (0, length] at which the speed of a stretch in
// `mode` reaches zero (or 0 when it starts at zero going the wrong way).
// The speed's zeros are found on pieces where it is monotone: within a
// piece shorter than half the damped period (all of it when the roots of
// a0 s^2 + a1 s + a2 are real), w'' obeys the homogeneous equation and is a
// sum of two exponentials (or a damped sine over less than half its
// period), so it changes sign at most once; between its zeros w' is
// monotone and changes sign at most once; between w''s zeros w is monotone.
std::optional<Point> first_stop(const Stretch& s, const MotorParameters& p, int mode, double length) {
  int pieces = 1;
  const double discriminant = p.a1 * p.a1 - 4 * p.a0 * p.a2;
  if (discriminant < 0) {
    const double damped = std::sqrt(-discriminant) / (2 * p.a0);
    pieces = static_cast<int>(std::ceil(length / (0.5 * std::numbers::pi / damped)));
  }
  Point start = s.at(0);
  for (int i = 1; i <= pieces; ++i) {
    const Point end = s.at(i == pieces ? length : length * i / pieces);
    std::vector<Point> jerk_split, monotone;
    split_at_sign_change(s, start, end, [](const Point& q) { return q.jerk; }, jerk_split);
    Point from = start;
    for (const Point& to : jerk_split) {
      split_at_sign_change(s, from, to, [](const Point& q) { return q.acceleration; }, monotone);
      from = to;
    }
    from = start;
    for (const Point& to : monotone) {
      if (mode * to.w <= 0) {
        if (mode * from.w <= 0) return from;  // at zero speed, going the wrong way
        if (to.w == 0) return to;
        return root_between(s, from, to, [](const Point& q) { return q.w; });
      }
      from = to;
    }
    start = end;
  }
  return std::nullopt;
}

// The mode at zero speed: turning forwards when the drive is beyond f1 (or
// at it and rising), backwards beyond -f2, else stuck.
int mode_at_rest(const MotorParameters& p, double drive, double slope) {
  if (drive > p.f1 || (drive == p.f1 && slope > 0)) return kForwards;
  if (drive < -p.f2 || (drive == -p.f2 && slope < 0)) return kBackwards;
  return kStuck;
}

}  // namespace

std::string motor_parameters_problem(const MotorParameters& p) {
  for (double v : {p.a0, p.a1, p.a2, p.f1, p.f2})
    if (!std::isfinite(v)) return "a parameter is not finite";
  if (!(p.a0 > 0)) return "a0 = " + format_number(p.a0) + " is no inertia (a0 > 0 is needed)";
  if (p.f1 + p.f2 < 0)
    return "the friction band [-f2, f1] = [" + format_number(-p.f2) + ", " + format_number(p.f1) + "] is empty";
  return "";
}

MotorTrajectory simulate_dcmotor(const MotorParameters& p, const std::vector<double>& t,
                                 const std::vector<double>& u, Hold hold, double y0, double w0) {
  if (const std::string problem = motor_parameters_problem(p); !problem.empty())
    throw std::invalid_argument("simulate_dcmotor: " + problem);
  if (t.size() != u.size()) throw std::invalid_argument("simulate_dcmotor: t and u differ in length");
  const size_t n = t.size();
  MotorTrajectory out;
  out.y.reserve(n);
  out.w.reserve(n);
  out.mode.reserve(n);
  const MotorExponential exponential(p);
  double y = y0, w = w0;
  int mode = sign(w);
  auto drive = [&](double uu) { return uu - p.a2 * y; };
  auto record = [&]() {
    out.y.push_back(y);
    out.w.push_back(w);
    out.mode.push_back(mode);
  };
  auto set_mode = [&](int m, double at) {
    if (m != mode) out.switch_times.push_back(at);
    mode = m;
  };
  for (size_t k = 0; k < n; ++k) {
    const double h = k + 1 < n ? t[k + 1] - t[k] : 0;
    const double slope = hold == Hold::Linear && h > 0 ? (u[k + 1] - u[k]) / h : 0;
    // The sample instant: a held drive may have jumped (or this is the
    // start), so a motor at rest decides again.
    if (w == 0) set_mode(mode_at_rest(p, drive(u[k]), slope), t[k]);
    if (k == 0) out.switch_times.clear();  // the start's decision is no change
    record();
    if (h <= 0) continue;
    double tau = 0;
    for (int switches = 0; tau < h; ++switches) {
      if (switches > kMaxSwitchesPerInterval)
        throw std::runtime_error("simulate_dcmotor: more than " + std::to_string(kMaxSwitchesPerInterval) +
                                 " changes of mode between t = " + format_number(t[k]) + " and " +
                                 format_number(t[k + 1]));
      const double u_now = u[k] + slope * tau;
      if (mode == kStuck) {
        // Stuck: y fixed, the drive u0 + slope tau - a2 y affine in tau; it
        // leaves the band (breakaway) where it reaches f1 rising or -f2
        // falling.
        const double d = drive(u_now);
        const double edge = slope > 0 ? p.f1 : -p.f2;
        const double at = slope != 0 ? tau + (edge - d) / slope : INFINITY;
        if (!(at < h)) break;
        tau = std::max(tau, at);  // a drive at the edge to rounding breaks away now
        // Breaking away at the band's edge: the stretch starts with the
        // drive exactly there (w' = 0, w'' = slope/a0 of the right sign).
        set_mode(slope > 0 ? kForwards : kBackwards, t[k] + tau);
        continue;
      }
      // At rest in a moving mode the motor is breaking away: beyond the
      // band after a sample's decision, or exactly at its edge after a
      // located breakaway (where the excess is 0, not a rounding error).
      const double friction = mode == kForwards ? p.f1 : -p.f2;
      const double excess =
          w == 0 && mode_at_rest(p, drive(u_now), slope) != mode ? 0 : drive(u_now) - friction;
      Stretch s(p, exponential, y, w, excess, slope);
      s.set_whole_length(h - tau);
      const std::optional<Point> stop = first_stop(s, p, mode, h - tau);
      if (!stop) {
        const Point end = s.at(h - tau);
        y = end.y;
        w = end.w;
        break;
      }
      // Zero speed: stop there exactly, then the drive decides.
      y = stop->y;
      w = 0;
      tau += stop->tau;
      set_mode(mode_at_rest(p, drive(u[k] + slope * tau), slope), t[k] + tau);
    }
  }
  return out;
}

OpenLoopComparison open_loop_comparison(const MotorData& d, const MotorParameters& p, Hold input_hold) {
  OpenLoopComparison c;
  const size_t n = d.t.size();
  if (n == 0) return c;
  c.y0 = d.y[0];
  if (!d.speed.empty()) {
    c.w0 = d.speed[0];
  } else if (n >= 3 && d.t[1] > d.t[0] && d.t[2] > d.t[1]) {
    // The derivative at t0 of the parabola through the first three samples.
    const double h1 = d.t[1] - d.t[0], h2 = d.t[2] - d.t[0];
    c.w0 = ((d.y[1] - d.y[0]) * h2 * h2 - (d.y[2] - d.y[0]) * h1 * h1) / (h1 * h2 * (h2 - h1));
  } else if (n >= 2 && d.t[1] > d.t[0]) {
    c.w0 = (d.y[1] - d.y[0]) / (d.t[1] - d.t[0]);
  }
  c.trajectory = simulate_dcmotor(p, d.t, d.u, input_hold, c.y0, c.w0);
  c.y_model = c.trajectory.y;
  c.y_error.resize(n);
  double squares = 0;
  for (size_t k = 0; k < n; ++k) {
    c.y_error[k] = d.y[k] - c.y_model[k];
    squares += c.y_error[k] * c.y_error[k];
    if (std::fabs(c.y_error[k]) > c.max_error) {
      c.max_error = std::fabs(c.y_error[k]);
      c.t_max_error = d.t[k];
    }
  }
  c.rms_error = std::sqrt(squares / static_cast<double>(n));
  return c;
}

}  // namespace clyde::interp
