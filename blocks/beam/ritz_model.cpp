#include "blocks/beam/ritz_model.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "interpreter/ops/dual.hpp"

namespace clyde::blocks::beam {

// The factorisation is sized here, not assigned later: moving an LDLT copies
// its status flag, which Eigen leaves uninitialised until a compute().
RitzModel::RitzModel(int n, const RitzBeam& beam) : beam_(beam), size_(n), ldlt_(n) {
  if (n < 2) throw std::invalid_argument("the Ritz model needs n >= 2");
  const int f = n - 1;  // the q's: powers 2..n
  // nu_j = int_0^L w (x/L)^j dx for j = 0..2n: every entry below is one.
  Eigen::VectorXd nu(2 * n + 1);
  for (int j = 0; j <= 2 * n; ++j) nu(j) = beam.rho * beam.L / (j + 1) + beam.m;
  const double L = beam.L;
  inertia_rigid_ = beam.I0 + L * L * nu(2);
  first_moment_ = L * nu(1);
  m_.resize(f, f);
  k_.resize(f, f);
  b_.resize(f);
  c_.resize(f);
  for (int i = 0; i < f; ++i) {
    const int k = i + 2;
    b_(i) = L * nu(k + 1);
    c_(i) = nu(k);
    for (int j = 0; j < f; ++j) {
      const int l = j + 2;
      m_(i, j) = nu(k + l);
      // int_0^L y''^2 dx with y'' = sum q_k k (k-1) (x/L)^(k-2) / L^2.
      k_(i, j) = beam.EI * k * (k - 1) * l * (l - 1) / ((k + l - 3) * L * L * L);
    }
  }
  d_.resize(n, n);
  rhs_.resize(n);
  pos_.resize(n);
  vel_.resize(n);
}

Eigen::MatrixXd RitzModel::mass_matrix(VectorIn z) const {
  const auto q = z.tail(size_ - 1);
  Eigen::MatrixXd d(size_, size_);
  d(0, 0) = inertia_rigid_ + q.dot(m_ * q);
  d.row(0).tail(size_ - 1) = b_.transpose();
  d.col(0).tail(size_ - 1) = b_;
  d.bottomRightCorner(size_ - 1, size_ - 1) = m_;
  return d;
}

Eigen::MatrixXd RitzModel::coriolis_matrix(VectorIn z, VectorIn zd) const {
  const auto q = z.tail(size_ - 1);
  const auto qd = zd.tail(size_ - 1);
  const Eigen::VectorXd mq = m_ * q;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(size_, size_);
  h(0, 0) = mq.dot(qd);
  h.row(0).tail(size_ - 1) = zd(0) * mq.transpose();
  h.col(0).tail(size_ - 1) = -zd(0) * mq;
  return h;
}

Eigen::VectorXd RitzModel::velocity_terms(VectorIn z, VectorIn zd) const {
  const Eigen::VectorXd mq = m_ * z.tail(size_ - 1);
  Eigen::VectorXd h(size_);
  h(0) = 2 * zd(0) * mq.dot(zd.tail(size_ - 1));
  h.tail(size_ - 1) = -zd(0) * zd(0) * mq;
  return h;
}

Eigen::VectorXd RitzModel::static_terms(VectorIn z) const {
  const auto q = z.tail(size_ - 1);
  const double c = std::cos(z(0)), s = std::sin(z(0)), g = beam_.g;
  Eigen::VectorXd out(size_);
  out(0) = g * (first_moment_ * c - c_.dot(q) * s);
  out.tail(size_ - 1) = k_ * q + g * c * c_;
  return out;
}

// Constants enter as T(...): the dual numbers have no mixed arithmetic with
// doubles, and for T = double the conversion is nothing.
template <class T>
T RitzModel::equations(const T* z, const T* zd, const T& tau, T* rhs) const {
  using std::cos;
  using std::sin;
  const int f = size_ - 1;
  const T* q = z + 1;
  const T* qd = zd + 1;
  const T w = zd[0], c = cos(z[0]), s = sin(z[0]), g(beam_.g);
  T qmq(0), qdmq(0), cq(0);
  for (int i = 0; i < f; ++i) {
    T mq(0), kq(0);  // (M q)_i, (K q)_i
    for (int j = 0; j < f; ++j) {
      mq = mq + T(m_(i, j)) * q[j];
      kq = kq + T(k_(i, j)) * q[j];
    }
    qmq = qmq + q[i] * mq;
    qdmq = qdmq + qd[i] * mq;
    cq = cq + T(c_(i)) * q[i];
    // -(H z')_q - C_q: centrifugal stiffening, the springs, gravity.
    rhs[i + 1] = w * w * mq - kq - g * c * T(c_(i));
  }
  rhs[0] = tau - T(2) * w * qdmq - g * (T(first_moment_) * c - cq * s);
  return T(inertia_rigid_) + qmq;
}

void RitzModel::factor(double d00) {
  const int f = size_ - 1;
  d_(0, 0) = d00;
  d_.row(0).tail(f) = b_.transpose();
  d_.col(0).tail(f) = b_;
  d_.bottomRightCorner(f, f) = m_;
  ldlt_.compute(d_);
}

void RitzModel::accelerations(VectorIn z, VectorIn zd, double tau,
                              Eigen::Ref<Eigen::VectorXd> zdd) {
  // z and zd are Refs that may not be contiguous: copied into scratch.
  pos_ = z;
  vel_ = zd;
  factor(equations(pos_.data(), vel_.data(), tau, rhs_.data()));
  zdd = ldlt_.solve(rhs_);
}

void RitzModel::acceleration_jacobian(VectorIn z, VectorIn zd, double tau,
                                      Eigen::Ref<Eigen::VectorXd> zdd,
                                      Eigen::Ref<Eigen::MatrixXd> jac) {
  using Tangent = interp::ad::Dual<1>;
  const int n = size_;
  accelerations(z, zd, tau, zdd);
  std::vector<Tangent> zt(n), zdt(n), rhs(n);
  for (int i = 0; i < n; ++i) {
    zt[i] = Tangent(z(i));
    zdt[i] = Tangent(zd(i));
  }
  Tangent taut(tau);
  // One direction a column: z_j, then z'_j, then tau.
  for (int col = 0; col <= 2 * n; ++col) {
    Tangent* seed = col < n ? &zt[col] : col < 2 * n ? &zdt[col - n] : &taut;
    seed->d[0] = 1;
    const Tangent d00 = equations(zt.data(), zdt.data(), taut, rhs.data());
    seed->d[0] = 0;
    for (int i = 0; i < n; ++i) jac(i, col) = rhs[i].d[0];
    jac(0, col) -= d00.d[0] * zdd(0);
  }
  jac = ldlt_.solve(Eigen::MatrixXd(jac));
}

double RitzModel::kinetic_energy(VectorIn z, VectorIn zd) const {
  return 0.5 * zd.dot(mass_matrix(z) * zd);
}

double RitzModel::potential_energy(VectorIn z) const {
  const auto q = z.tail(size_ - 1);
  return 0.5 * q.dot(k_ * q) +
         beam_.g * (first_moment_ * std::sin(z(0)) + c_.dot(q) * std::cos(z(0)));
}

Eigen::MatrixXd RitzModel::stiffness_at_rest() const {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(size_, size_);
  k.bottomRightCorner(size_ - 1, size_ - 1) = k_;
  // Gravity adds nothing here: its terms g (s1 cos theta - c'q sin theta)
  // and g c cos theta have zero gradient at theta = 0, q = 0 (the
  // horizontal beam is no equilibrium under gravity, but its stiffness there
  // is the beam's alone).
  return k;
}

}  // namespace clyde::blocks::beam
