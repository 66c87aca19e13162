#include "blocks/beam/cantilever_modes.hpp"

#include <cmath>
#include <numbers>

#include "blocks/beam/frequency_equations.hpp"

namespace clyde::blocks::beam {

double CantileverMode::shape(double xi) const {
  const double u = x * xi;
  // cosh u - sigma sinh u = ((1 - sigma) e^u + (1 + sigma) e^-u) / 2, with
  // 1 - sigma = (sin x - cos x - e^-x) / (sinh x + sin x) written so that
  // nothing of size e^x is formed.
  const double ex = std::exp(-x);
  const double denom = (1 - ex * ex) / 2 + ex * std::sin(x);  // (sinh x + sin x) e^-x
  const double one_minus_sigma_eu = std::exp(u - x) * (std::sin(x) - std::cos(x) - ex) / denom;
  const double hyperbolic = (one_minus_sigma_eu + (1 + sigma) * std::exp(-u)) / 2;
  return hyperbolic - std::cos(u) + sigma * std::sin(u);
}

std::vector<CantileverMode> cantilever_modes(int n) {
  std::vector<CantileverMode> modes;
  const std::vector<double> roots =
      real_roots(&clamped_free, n, std::numbers::pi / 16, std::numbers::pi * (n + 2));
  for (double x : roots) {
    const double ex = std::exp(-x);
    // (cosh x + cos x) / (sinh x + sin x), both scaled by e^-x.
    const double sigma = ((1 + ex * ex) / 2 + ex * std::cos(x)) / ((1 - ex * ex) / 2 + ex * std::sin(x));
    modes.push_back({.x = x, .sigma = sigma});
  }
  return modes;
}

ModalModel modal_model(const BeamParameters& p, int n) {
  ModalModel mm;
  mm.modes = cantilever_modes(n);
  const int size = n + 1;
  mm.mass = Eigen::MatrixXd::Zero(size, size);
  mm.stiffness = Eigen::MatrixXd::Zero(size, size);
  mm.outputs = Eigen::MatrixXd::Zero(3, size);
  mm.input = Eigen::VectorXd::Zero(size);
  const double L = p.L, w0 = p.frequency_scale();
  mm.mass(0, 0) = p.total_inertia();
  mm.input(0) = 1;
  mm.outputs(0, 0) = 1;
  mm.outputs(2, 0) = 1;
  for (int r = 1; r <= n; ++r) {
    const CantileverMode& mode = mm.modes[static_cast<size_t>(r - 1)];
    const double tip = mode.shape(1), omega = mode.x * mode.x * w0;
    mm.mass(0, r) = mm.mass(r, 0) = p.rho * L * L * mode.first_moment() + p.m * L * tip;
    for (int s = 1; s <= n; ++s)
      mm.mass(r, s) = p.m * tip * mm.modes[static_cast<size_t>(s - 1)].shape(1);
    mm.mass(r, r) += p.rho * L;
    mm.stiffness(r, r) = p.rho * L * omega * omega;
    if (p.a > 0) mm.input(r) = mode.shape(p.a / L) / p.a;
    mm.outputs(1, r) = tip;
    mm.outputs(2, r) = tip / L;
  }
  return mm;
}

}  // namespace clyde::blocks::beam
