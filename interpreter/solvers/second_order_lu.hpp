// The Newton matrix of a second-order system solved through a half-size
// matrix. A mechanical model's states are positions q and velocities v with
// q' = v, so df/dy = J = [[0, I], [A, B]] and CVODE's Newton matrix
// M = I - gamma J = [[I, -gamma I], [-gamma A, I - gamma B]]. Writing
// M x = b by blocks, the first rows give x_q = b_q + gamma x_v; put into the
// second rows, -gamma A (b_q + gamma x_v) + (I - gamma B) x_v = b_v, that is
//   (I - gamma B - gamma^2 A) x_v = b_v + gamma A b_q,
// a system of half the size: its LU costs an eighth of the whole one's.
//
// In general (any order of the states, any values): a state p whose
// derivative depends on one other state v(p) only (row p of J has its one
// non-zero in column v(p)) has M_pp = 1 and M_pv = -gamma J_pv, so
// x_p = b_p + gamma J_pv x_v; with P those states and W the others (every
// v(p) in W) the rest is the Schur complement S x_W = r,
//   S = M_WW - M_WP M_PW   (M_PP = I, M_PW one entry a row)
//   r = b_W  - M_WP b_P,
// exact for whatever values J holds: only the pattern is assumed, and it is
// checked at every factorisation (when a row gained a non-zero the rows are
// looked for again; with none left, the whole LU of M).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace clyde::interp {

// Rows of df/dy that the elimination above removes: `rows[k]`'s only
// non-zero is in column `partners[k]` (not its own: a state whose derivative
// is a function of one other state, as a position's is its velocity), and
// no partner is itself eliminated (of a chain x1' = x2, x2' = x3, x1 goes,
// x2 stays).
struct SecondOrderRows {
  std::vector<int> rows, partners;
  bool empty() const { return rows.empty(); }
};
SecondOrderRows find_second_order_rows(const Eigen::Ref<const Eigen::MatrixXd>& m);

// Factors M = I - gamma J by the Schur complement of the rows found in J
// (kept while they hold; the whole LU when there are none), and solves.
class SecondOrderLu {
 public:
  enum class Status { Ok, Singular };

  SecondOrderLu() = default;
  SecondOrderLu(const SecondOrderLu&) = delete;  // plan_ points into this
  SecondOrderLu& operator=(const SecondOrderLu&) = delete;

  // `singular_column` (from 1, as SUNDIALS reports) is set when Singular.
  Status factor(const Eigen::Ref<const Eigen::MatrixXd>& jacobian, double gamma,
                long& singular_column);
  // x = M^-1 b for the last matrix factored (x may be b).
  void solve(const double* b, double* x) const;

  // The rows eliminated (empty: none found, every factorisation whole).
  const SecondOrderRows& rows() const { return rows_; }
  long structured_factorisations() const { return structured_; }
  long whole_factorisations() const { return whole_count_; }
  // What the factorisations did, for `disp solver`: "" when none used the
  // Schur complement, else e.g. "LU of the 65-state Schur complement (65
  // eliminated)" (the last one's sizes), and how many were whole if some
  // were.
  std::string describe() const;

 private:
  bool pattern_holds(const Eigen::Ref<const Eigen::MatrixXd>& j) const;
  void set_rows(SecondOrderRows rows, int n);

  bool structured_now_ = false;
  int n_ = 0;
  SecondOrderRows rows_;
  std::vector<int> kept_;                // W, ascending
  std::vector<int> kept_index_;          // state -> its index in W, or -1
  Eigen::VectorXd coupling_;                    // M_p,v(p) of each row p
  Eigen::MatrixXd schur_, eliminated_columns_;  // S, and M_WP
  Eigen::MatrixXd whole_;                       // M, when the pattern fails
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu_, whole_lu_;
  mutable Eigen::VectorXd r_, x_kept_, b_eliminated_;
  // What a solve reads, gathered at each Schur factorisation (solve() runs
  // once a Newton iteration, factor() seldom).
  struct Plan {
    size_t w = 0, k = 0;  // kept and eliminated states
    const int *kept = nullptr, *rows = nullptr, *partners = nullptr, *perm = nullptr;
    const double *mwp = nullptr, *lu = nullptr, *coupling = nullptr;  // M_WP, S's LU
    double *r = nullptr, *bp = nullptr, *y = nullptr;                 // scratch
    // The written-out solve for these sizes, chosen once a factorisation;
    // nullptr: Eigen's (large sizes).
    void (*written_out)(const Plan&, const double* b, double* x) = nullptr;
  };
  Plan plan_;
  long structured_ = 0, whole_count_ = 0;
  size_t described_kept_ = 0, described_rows_ = 0;  // of the last Schur complement
};

}  // namespace clyde::interp
