#include "interpreter/ident/fit_results.hpp"

namespace clyde::interp {

Results fit_results(const std::vector<double>& t, const LeastSquaresFit& fit, const Eigen::VectorXd& phi,
                    const MotorData* data, const OpenLoopComparison* open_loop) {
  Results r;
  r.time = t;
  r.names = {"phi", "phi_hat", "residual"};
  const bool compared = data && open_loop && open_loop->y_model.size() == t.size();
  if (compared) r.names.insert(r.names.end(), {"u", "y", "y_model", "y_error"});
  r.data.reserve(t.size() * r.names.size());
  for (size_t k = 0; k < t.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    r.data.push_back(phi(i));
    r.data.push_back(fit.phi_hat(i));
    r.data.push_back(phi(i) - fit.phi_hat(i));
    if (compared) {
      r.data.push_back(data->u[k]);
      r.data.push_back(data->y[k]);
      r.data.push_back(open_loop->y_model[k]);
      r.data.push_back(open_loop->y_error[k]);
    }
  }
  r.variables.assign(r.names.size(), -1);
  r.t_start = t.empty() ? 0 : t.front();
  r.t_end = r.t_reached = t.empty() ? 0 : t.back();
  return r;
}

}  // namespace clyde::interp
