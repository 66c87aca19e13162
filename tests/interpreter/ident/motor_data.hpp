// Data from the DC motor of thesis eq. 6-1 with known parameters, for the
// identification tests: signals whose friction direction is known in
// closed form, so that no simulation of sticking (and none of its
// chattering) is involved.
#pragma once

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <random>
#include <vector>

#include "interpreter/ident/dcmotor_structure.hpp"

namespace clyde::test {

struct Theta {
  double a0, a1, a2, f1, f2;
};

// Thesis section 6.2.3's motor.
inline constexpr Theta kThesisMotor{0.8, 3, 0.5, 26, 10};

inline double forwards_of(double w) { return w > 0 ? 1 : 0; }    // sign(w + |w|)
inline double backwards_of(double w) { return w < 0 ? -1 : 0; }  // sign(w - |w|)

// Exact regressors: a motor with a2 only (a0 = a1 = 0), so that y = (u -
// friction)/a2 is piecewise constant like u and the friction's direction,
// all three held over every sample interval. The speed is a given signal
// (cos 2 pi 0.4 t), u a drive of two tones held at the samples.
inline interp::MotorData held_a2_motor(const Theta& th, double h, int n) {
  interp::MotorData d;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double w = std::cos(2 * M_PI * 0.4 * t + 0.3);
    const double u = 60 * std::sin(2 * M_PI * 0.7 * t) + 25 * std::sin(2 * M_PI * 2.3 * t);
    d.t.push_back(t);
    d.u.push_back(u);
    d.speed.push_back(w);
    d.y.push_back((u - th.f1 * forwards_of(w) - th.f2 * backwards_of(w)) / th.a2);
  }
  return d;
}

// The full motor sampled every h, starting at rest (the filters start at
// rest too, so no initial-condition transient enters): y = 2 (1 - cos 2 pi
// 0.5 t) + 0.6 (1 - cos 2 pi 1.7 t) (two tones, so that y'' and y are not
// proportional), its speed and acceleration in closed form, u = a0 y'' +
// a1 y' + a2 y + f1 sigma+ + f2 sigma- from eq. 6-1. The speed crosses zero
// with a non-zero acceleration, so the motor never sticks.
inline interp::MotorData smooth_motor(const Theta& th, double h, int n) {
  interp::MotorData d;
  const double w1 = 2 * M_PI * 0.5, w2 = 2 * M_PI * 1.7;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double y = 2 * (1 - std::cos(w1 * t)) + 0.6 * (1 - std::cos(w2 * t));
    const double v = 2 * w1 * std::sin(w1 * t) + 0.6 * w2 * std::sin(w2 * t);
    const double acc = 2 * w1 * w1 * std::cos(w1 * t) + 0.6 * w2 * w2 * std::cos(w2 * t);
    d.t.push_back(t);
    d.y.push_back(y);
    d.speed.push_back(v);
    d.u.push_back(th.a0 * acc + th.a1 * v + th.a2 * y + th.f1 * forwards_of(v) + th.f2 * backwards_of(v));
  }
  return d;
}

// A sampled controller's drive: u held over every interval (100 sin (2 pi
// 0.5 t + 1) + 40 sin 2 pi 1.3 t at t_k), the motor integrated exactly between
// the samples (the matrix exponential of [A b; 0 0]) and its speed's zero
// crossings located by bisection to 1e-14 s, the friction switching there.
// Starts at rest, turning forwards. Throws if the motor would stick (the
// drive inside the friction band at a reversal), which this drive avoids.
inline interp::MotorData held_drive_motor(const Theta& th, double h, int n) {
  Eigen::Matrix2d A;
  A << 0, 1, -th.a2 / th.a0, -th.a1 / th.a0;
  const Eigen::Vector2d b(0, 1 / th.a0);
  // x(tau) from x(0) under the constant force c.
  auto advance = [&](const Eigen::Vector2d& x, double c, double tau) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    M.topLeftCorner<2, 2>() = A * tau;
    M.block<2, 1>(0, 2) = b * tau;
    const Eigen::Matrix3d E = M.exp();
    return Eigen::Vector2d(E.topLeftCorner<2, 2>() * x + E.block<2, 1>(0, 2) * c);
  };
  interp::MotorData d;
  Eigen::Vector2d x(0, 0);
  int dir = 1;  // +1 forwards (friction f1), -1 backwards (friction -f2)
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double u = 100 * std::sin(2 * M_PI * 0.5 * t + 1) + 40 * std::sin(2 * M_PI * 1.3 * t);
    d.t.push_back(t);
    d.u.push_back(u);
    d.y.push_back(x(0));
    d.speed.push_back(x(1));
    double left = h;  // of this interval
    while (left > 0) {
      const double c = u - (dir > 0 ? th.f1 : -th.f2);
      const Eigen::Vector2d end = advance(x, c, left);
      if (end(1) * dir >= 0) {
        x = end;
        break;
      }
      double lo = 0, hi = left;  // w has dir's sign at lo, not at hi
      while (hi - lo > 1e-14)
        (advance(x, c, 0.5 * (lo + hi))(1) * dir > 0 ? lo : hi) = 0.5 * (lo + hi);
      x = advance(x, c, hi);
      x(1) = 0;
      left -= hi;
      const double drive = u - th.a2 * x(0);
      if (dir > 0 && drive < -th.f2) dir = -1;
      else if (dir < 0 && drive > th.f1) dir = 1;
      else throw std::runtime_error("the motor sticks at t = " + std::to_string(t + h - left));
    }
  }
  return d;
}

inline std::vector<double> theta_vector(const Theta& th) { return {th.a0, th.a1, th.a2, th.f1, th.f2}; }

}  // namespace clyde::test
