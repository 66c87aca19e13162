#include "interpreter/ident/output_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "interpreter/text/number_format.hpp"

namespace clyde::interp {
namespace {

// The free parameters as a vector x, and back.
struct Free {
  std::vector<Eigen::Index> index;  // positions in p
  Eigen::VectorXd base;             // p with the fixed ones' values

  Eigen::VectorXd full(const Eigen::VectorXd& x) const {
    Eigen::VectorXd p = base;
    for (size_t j = 0; j < index.size(); ++j) p(index[j]) = x(static_cast<Eigen::Index>(j));
    return p;
  }
};

class Fitter {
 public:
  Fitter(const OutputErrorProblem& pr, std::string& why) : pr_(pr), why_(why) {
    free_.base = pr.start;
    for (size_t j = 0; j < pr.names.size(); ++j)
      if (!pr.fixed[j]) free_.index.push_back(static_cast<Eigen::Index>(j));
  }

  std::optional<OutputErrorFit> run() {
    const Eigen::Index n = static_cast<Eigen::Index>(free_.index.size());
    if (n == 0) return failed("no parameter is free");
    Eigen::VectorXd x(n);
    for (Eigen::Index j = 0; j < n; ++j) x(j) = pr_.start(free_.index[static_cast<size_t>(j)]);
    Eigen::VectorXd r;
    std::string problem;
    if (!evaluate(x, r, problem)) return failed("at the start: " + problem);
    const Eigen::Index N = r.size();
    if (N < n + 1)
      return failed(count_text(N, "residual") + " cannot determine " + count_text(n, "free parameter") +
                    " (at least " + std::to_string(n + 1) + " are needed)");
    const double start_rss = r.squaredNorm();
    Eigen::MatrixXd J;
    if (!jacobian(x, r, J)) return std::nullopt;
    Eigen::VectorXd D = J.colwise().norm().transpose();
    // Marquardt's scaling, as MINPACK's lmder: the largest column norm seen.
    for (Eigen::Index j = 0; j < n; ++j)
      if (D(j) == 0) return failed("'" + pr_.names[static_cast<size_t>(free_.index[static_cast<size_t>(j)])] +
                                   "' does not change the outputs: fix it or use richer data");
    double lambda = 1e-3;  // relative to the scaled J^T J, whose diagonal is 1
    double nu = 2;
    std::string converged;
    // Whether J is by differences at x (or one accepted, converging step
    // before it); after Broyden's updates it is not, and a decision that
    // needs it (a rejected step, convergence) has it evaluated again.
    bool fresh = true;
    auto refresh = [&] {
      if (!jacobian(x, r, J)) return false;
      D = D.cwiseMax(J.colwise().norm().transpose());
      fresh = true;
      return true;
    };
    for (;;) {
      const double rss = r.squaredNorm();
      // The cosine test: r orthogonal to every column of J.
      const Eigen::VectorXd g = J.transpose() * r;
      double cosine = 0;
      for (Eigen::Index j = 0; j < n; ++j)
        cosine = std::max(cosine, std::abs(g(j)) / (J.col(j).norm() * std::sqrt(rss)));
      if (rss == 0 || cosine <= pr_.g_tolerance) {
        if (!fresh) {
          if (!refresh()) return std::nullopt;
          continue;
        }
        converged = rss == 0 ? "zero residual" : "the residual orthogonal to the Jacobian";
        break;
      }
      if (iterations_ >= pr_.max_iterations)
        return failed("no convergence in " + count_text(pr_.max_iterations, "iteration") + " (rms error " +
                      format_number(std::sqrt(rss / static_cast<double>(N)), 3) + ")");
      // min ||J dx + r||^2 + lambda ||D dx||^2 through J = Q R once, then the
      // small stacked [R; sqrt(lambda) D] for each lambda tried (MINPACK's
      // qrsolv): never the normal equations.
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
      const Eigen::MatrixXd R = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
      const Eigen::VectorXd qtr = (qr.householderQ().transpose() * r).head(n);
      // The standard errors at x (J's R, sigma^2 = RSS / (N - n)): a step
      // far inside them changes nothing the data can tell.
      Eigen::VectorXd se = Eigen::VectorXd::Zero(n);
      if ((R.diagonal().array() != 0).all()) {
        const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(n, n));
        se = (rss / static_cast<double>(N - n) * Rinv.rowwise().squaredNorm().array()).sqrt().matrix();
      }
      bool refreshed = false;
      for (;;) {
        Eigen::MatrixXd A(2 * n, n);
        A.topRows(n) = R;
        A.bottomRows(n) = (std::sqrt(lambda) * D).asDiagonal();
        Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * n);
        b.head(n) = -qtr;
        const Eigen::VectorXd dx = A.householderQr().solve(b);
        const double step = (D.cwiseProduct(dx)).norm();
        const double size = (D.cwiseProduct(x)).norm();
        const double predicted = rss - (r + J * dx).squaredNorm();
        Eigen::VectorXd x_new = x + dx, r_new;
        std::string trial_problem;
        const bool ok = evaluate(x_new, r_new, trial_problem);
        const double rss_new = ok ? r_new.squaredNorm() : std::numeric_limits<double>::infinity();
        const double rho = predicted > 0 ? (rss - rss_new) / predicted : -1;
        if (ok && rho > 0 && rss_new < rss) {
          lambda *= std::max(1.0 / 3, 1 - std::pow(2 * rho - 1, 3));  // Nielsen's update
          nu = 2;
          x = x_new;
          r.swap(r_new);
          ++iterations_;
          if ((dx.array().abs() <= pr_.se_tolerance * se.array()).all())
            converged = "a step below " + format_number(pr_.se_tolerance) + " of every standard error";
          else if (step <= pr_.x_tolerance * size) converged = "a step below " + format_number(pr_.x_tolerance) + " relative";
          else if (rss - rss_new <= pr_.f_tolerance * rss && predicted <= pr_.f_tolerance * rss)
            converged = "a reduction of the sum of squares below " + format_number(pr_.f_tolerance) + " relative";
          if (converged.empty() && broyden()) {
            // Broyden's rank-one update: J dx = r_new - r from now on.
            J += ((r - r_new) - J * dx) * dx.transpose() / dx.squaredNorm();
            D = D.cwiseMax(J.colwise().norm().transpose());
            fresh = false;
          }
          break;
        }
        // A rejection by an updated Jacobian may be the update's fault: the
        // same step again with the differences at x.
        if (!fresh) {
          refreshed = true;
          break;
        }
        // Rejected (worse, or the trial could not be evaluated: outside a
        // parameter's range, a simulation that failed): a shorter step.
        if ((dx.array().abs() <= pr_.se_tolerance * se.array()).all()) {
          converged = "no smaller sum of squares within " + format_number(pr_.se_tolerance) +
                      " of every standard error";
          break;
        }
        if (step <= pr_.x_tolerance * size) {
          converged = "no smaller sum of squares within " + format_number(pr_.x_tolerance) + " relative";
          break;
        }
        lambda *= nu;
        nu *= 2;
        if (!std::isfinite(lambda)) return failed("no step reduces the sum of squares");
      }
      // Converged: the last Jacobian by differences stays, computed one
      // step (a tiny one, or none) before x, for the standard errors.
      if (!converged.empty() && fresh) break;
      if (!converged.empty() || refreshed || !broyden()) {
        converged.clear();
        if (!refresh()) return std::nullopt;
      }
    }

    OutputErrorFit f;
    f.names = pr_.names;
    f.fixed = pr_.fixed;
    f.theta = free_.full(x);
    f.residual = r;
    f.rss = r.squaredNorm();
    f.samples = static_cast<int>(N);
    f.free_parameters = static_cast<int>(n);
    f.rms_error = std::sqrt(f.rss / static_cast<double>(N));
    f.start_rms_error = std::sqrt(start_rss / static_cast<double>(N));
    f.iterations = iterations_;
    f.evaluations = evaluations_;
    f.jacobian_evaluations = jacobian_evaluations_;
    f.converged = converged;
    // sigma^2 (J^T J)^-1 = sigma^2 P R^-1 R^-T P^T from J P = Q R.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < n) {
      std::string names;
      for (Eigen::Index j = qr.rank(); j < n; ++j)
        names += (names.empty() ? "" : ", ") +
                 pr_.names[static_cast<size_t>(free_.index[static_cast<size_t>(qr.colsPermutation().indices()(j))])];
      return failed("the data do not determine every free parameter at the solution (" + names +
                    " depend on the others): fix one or use richer data");
    }
    const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(n, n).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(n, n));
    const double sigma2 = f.rss / static_cast<double>(N - n);
    const Eigen::VectorXd var_permuted = sigma2 * Rinv.rowwise().squaredNorm();
    f.standard_error = Eigen::VectorXd::Zero(pr_.start.size());
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index j = qr.colsPermutation().indices()(k);
      f.standard_error(free_.index[static_cast<size_t>(j)]) = std::sqrt(var_permuted(k));
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
    f.condition = sv(0) / sv(n - 1);
    return f;
  }

 private:
  bool broyden() const { return pr_.broyden && !pr_.jacobian; }

  std::optional<OutputErrorFit> failed(const std::string& why) {
    why_ = why;
    return std::nullopt;
  }

  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string& problem) {
    ++evaluations_;
    if (!pr_.residuals(free_.full(x), r, problem)) return false;
    if (!r.allFinite()) {
      problem = "the residuals are not finite";
      return false;
    }
    return true;
  }

  // The problem's own Jacobian's free columns.
  bool given_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    ++jacobian_evaluations_;
    Eigen::MatrixXd all;
    std::string problem;
    if (!pr_.jacobian(free_.full(x), all, problem)) {
      why_ = "the Jacobian cannot be had: " + problem;
      return false;
    }
    if (all.rows() != r.size() || all.cols() != pr_.start.size()) {
      why_ = "the Jacobian has " + std::to_string(all.rows()) + " x " + std::to_string(all.cols()) +
             " entries, not " + std::to_string(r.size()) + " x " + std::to_string(pr_.start.size());
      return false;
    }
    if (!all.allFinite()) {
      why_ = "the Jacobian is not finite";
      return false;
    }
    J.resize(r.size(), x.size());
    for (Eigen::Index j = 0; j < x.size(); ++j) J.col(j) = all.col(free_.index[static_cast<size_t>(j)]);
    return true;
  }

  // Central differences; one-sided where one side cannot be evaluated (a
  // parameter at the edge of its range).
  bool jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    if (pr_.jacobian) return given_jacobian(x, r, J);
    const Eigen::Index n = x.size();
    J.resize(r.size(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Index p = free_.index[static_cast<size_t>(j)];
      const double scale = std::max(std::abs(x(j)), std::abs(pr_.start(p)));
      const double h = pr_.relative_step * (scale > 0 ? scale : 1);
      Eigen::VectorXd xp = x, xm = x, rp, rm;
      xp(j) += h;
      xm(j) -= h;
      std::string up_problem, down_problem;
      const bool up = evaluate(xp, rp, up_problem);
      const bool down = evaluate(xm, rm, down_problem);
      if (up && down) J.col(j) = (rp - rm) / (xp(j) - xm(j));
      else if (up) J.col(j) = (rp - r) / (xp(j) - x(j));
      else if (down) J.col(j) = (r - rm) / (x(j) - xm(j));
      else {
        why_ = "the Jacobian's column of '" + pr_.names[static_cast<size_t>(p)] + "' cannot be had: " + up_problem;
        return false;
      }
    }
    return true;
  }

  const OutputErrorProblem& pr_;
  std::string& why_;
  Free free_;
  int iterations_ = 0;
  int evaluations_ = 0;
  int jacobian_evaluations_ = 0;
};

}  // namespace

std::optional<OutputErrorFit> fit_output_error(const OutputErrorProblem& problem, std::string& why) {
  return Fitter(problem, why).run();
}

}  // namespace clyde::interp
