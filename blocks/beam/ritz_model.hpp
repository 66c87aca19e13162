// Thesis section 4.4: the one-link flexible arm by the Ritz-Kantorovitch
// method. A uniform Euler-Bernoulli beam (EI, rho, L) clamped to a hub of
// inertia I0 turning by theta, a point mass m at its tip, its deflection
// from the hub's axis
//   y(x, t) = sum_{k=2..n} q_k(t) (x/L)^k
// (k = 0, 1 are left out: y(0) = y'(0) = 0 at the clamp). The thesis writes
// beta_k x^k; q_k = beta_k L^k here, so that every q_k is a length (the
// deflection that term gives at the tip) and the matrices do not mix powers
// of L (for L = 1 the two are the same). A point of the beam is, in the
// base frame (eqs. 4-34, 4-35),
//   X0 = x cos(theta) - y sin(theta),  Y0 = x sin(theta) + y cos(theta),
// so its speed^2 is theta'^2 (x^2 + y^2) + 2 theta' x y' + y'^2: the kinetic
// energy holds the centrifugal stiffening (theta'^2 y^2) exactly. Strain
// energy EI/2 int y''^2 dx; gravity g along -Y0 (theta = 0 is horizontal,
// the beam bending in the vertical plane; g = 0 for a horizontal plane).
// Lagrange's equations in z = (theta, q_2, ..., q_n) give eq. 4-36:
//   D(z) z'' + H(z, z') z' + C(z) = (tau, 0, ..., 0).
// Every entry is a closed form in the moments nu_j = int_0^L w (x/L)^j dx
// of the mass w = rho + m delta(x - L): nu_j = rho L/(j+1) + m.
#pragma once

#include <Eigen/Dense>

namespace clyde::blocks::beam {

struct RitzBeam {
  double EI = 50;   // N m^2
  double rho = 1;   // kg/m
  double L = 1;     // m
  double I0 = 0;    // kg m^2, the hub
  double m = 0;     // kg, the tip mass
  double g = 0;     // m/s^2, along -Y0
};

using VectorIn = const Eigen::Ref<const Eigen::VectorXd>&;

class RitzModel {
 public:
  // The highest power n >= 2: n generalised coordinates (theta and n - 1 q's).
  RitzModel(int n, const RitzBeam& beam);

  int coordinates() const { return size_; }
  const RitzBeam& beam() const { return beam_; }

  // D(z): I_rigid + q' M q in the corner (the beam's inertia about the hub
  // grows with its deflection), the coupling b and the flexible mass M.
  // Symmetric positive definite when rho > 0.
  Eigen::MatrixXd mass_matrix(VectorIn z) const;
  // H(z, z') in the Christoffel form (D' - 2 H skew-symmetric):
  //   [ q'M q'      theta' (M q)' ]
  //   [ -theta' M q      0        ]
  // so that H z' = (2 theta' q'M q', -theta'^2 M q): Coriolis on the hub,
  // centrifugal stiffening of the beam.
  Eigen::MatrixXd coriolis_matrix(VectorIn z, VectorIn zd) const;
  // H(z, z') z' without forming H.
  Eigen::VectorXd velocity_terms(VectorIn z, VectorIn zd) const;
  // C(z) = dV/dz: (g (s1 cos theta - c'q sin theta), K q + g c cos theta),
  // s1 the first moment of the mass, c_k = nu_k, K the stiffness.
  Eigen::VectorXd static_terms(VectorIn z) const;

  // z'' = D^-1 (tau e1 - H z' - C), by an LDL' factorisation of D (kept
  // between calls, so that no memory is taken).
  void accelerations(VectorIn z, VectorIn zd, double tau, Eigen::Ref<Eigen::VectorXd> zdd);
  // z'' as accelerations() gives it and its exact Jacobian jac = dz''/d(z,
  // z', tau), n x (2n + 1): columns z, then z', then tau. The same equations
  // run over dual numbers give d(rhs) and dD, and differentiating D z'' = rhs
  // gives D jac = d(rhs) - dD z'' (of D only D_00 moves, with the q's).
  void acceleration_jacobian(VectorIn z, VectorIn zd, double tau, Eigen::Ref<Eigen::VectorXd> zdd,
                             Eigen::Ref<Eigen::MatrixXd> jac);

  double kinetic_energy(VectorIn z, VectorIn zd) const;
  // Strain plus gravity (zero with the beam straight along X0).
  double potential_energy(VectorIn z) const;

  // y(L) = sum q_k.
  static double tip_deflection(VectorIn z) { return z.tail(z.size() - 1).sum(); }

  // The constant blocks of D and C, in the q's alone (n - 1 square): the
  // flexible mass M_kl = nu_(k+l) and the stiffness
  // K_kl = EI k(k-1) l(l-1) / ((k+l-3) L^3).
  const Eigen::MatrixXd& flexible_mass() const { return m_; }
  const Eigen::MatrixXd& stiffness() const { return k_; }
  // Linearised about the straight, resting beam (z = z' = 0): D(0) z'' +
  // dC/dz(0) z = 0, dC/dz(0) = diag(0, K) (gravity's gradient vanishes
  // there). theta has no stiffness: a rigid mode at frequency 0.
  Eigen::MatrixXd stiffness_at_rest() const;

 private:
  // The one statement of the equations of motion, over doubles or dual
  // numbers: writes rhs = tau e1 - H z' - C (n entries) and returns D_00.
  template <class T>
  T equations(const T* z, const T* zd, const T& tau, T* rhs) const;
  // Fills d_ with D (D_00 given) and factorises it into ldlt_.
  void factor(double d00);

  RitzBeam beam_;
  int size_;
  double inertia_rigid_, first_moment_;  // I0 + int w x^2, int w x
  Eigen::MatrixXd m_, k_;
  Eigen::VectorXd b_, c_;                // int w x (x/L)^k, int w (x/L)^k
  Eigen::MatrixXd d_;                    // scratch for accelerations()
  Eigen::VectorXd rhs_, pos_, vel_;  // scratch: the right-hand side, z and z' copied
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace clyde::blocks::beam
