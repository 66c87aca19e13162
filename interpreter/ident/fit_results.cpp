#include "interpreter/ident/fit_results.hpp"

namespace clyde::interp {

Results fit_results(const std::vector<double>& t, const LeastSquaresFit& fit, const Eigen::VectorXd& phi) {
  Results r;
  r.time = t;
  r.names = {"phi", "phi_hat", "residual"};
  r.data.reserve(t.size() * 3);
  for (size_t k = 0; k < t.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    r.data.push_back(phi(i));
    r.data.push_back(fit.phi_hat(i));
    r.data.push_back(phi(i) - fit.phi_hat(i));
  }
  r.variables.assign(r.names.size(), -1);
  r.t_start = t.empty() ? 0 : t.front();
  r.t_end = r.t_reached = t.empty() ? 0 : t.back();
  return r;
}

}  // namespace clyde::interp
