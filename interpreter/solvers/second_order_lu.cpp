#include "interpreter/solvers/second_order_lu.hpp"

namespace clyde::interp {

SecondOrderRows find_second_order_rows(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  const int n = static_cast<int>(m.rows());
  // Non-zeros of each row and the column of the last one, counted column by
  // column (the storage order); a row with its own column is first order.
  std::vector<int> count(static_cast<size_t>(n), 0), column(static_cast<size_t>(n), -1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (m(i, j) != 0) {
        ++count[static_cast<size_t>(i)];
        column[static_cast<size_t>(i)] = j;
      }
  SecondOrderRows found;
  std::vector<char> eliminated(static_cast<size_t>(n), 0), partner(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<size_t>(i);
    if (count[u] != 1 || column[u] == i || partner[u]) continue;  // a partner stays in W
    const auto v = static_cast<size_t>(column[u]);
    if (eliminated[v]) continue;
    eliminated[u] = 1;
    partner[v] = 1;
    found.rows.push_back(i);
    found.partners.push_back(column[u]);
  }
  return found;
}

void SecondOrderLu::set_rows(SecondOrderRows rows, int n) {
  rows_ = std::move(rows);
  n_ = n;
  kept_.clear();
  kept_index_.assign(static_cast<size_t>(n), -1);
  std::vector<char> eliminated(static_cast<size_t>(n), 0);
  for (int p : rows_.rows) eliminated[static_cast<size_t>(p)] = 1;
  for (int i = 0; i < n; ++i)
    if (!eliminated[static_cast<size_t>(i)]) {
      kept_index_[static_cast<size_t>(i)] = static_cast<int>(kept_.size());
      kept_.push_back(i);
    }
  const auto k = static_cast<Eigen::Index>(rows_.rows.size());
  const auto w = static_cast<Eigen::Index>(kept_.size());
  coupling_.resize(k);
  schur_.resize(w, w);
  eliminated_columns_.resize(w, k);
  r_.resize(w);
  b_eliminated_.resize(k);
  x_kept_.resize(w);
}

bool SecondOrderLu::pattern_holds(const Eigen::Ref<const Eigen::MatrixXd>& j) const {
  if (j.rows() != n_) return false;
  for (size_t k = 0; k < rows_.rows.size(); ++k) {
    const int p = rows_.rows[k], v = rows_.partners[k];
    for (int c = 0; c < n_; ++c)
      if (c != v && j(p, c) != 0) return false;
  }
  return true;
}

namespace {

// Up to kWrittenOut kept states, written out over the factors' storage
// rather than through Eigen's product and triangular solves, whose dispatch
// and blocking cost several times the arithmetic at these sizes (a Newton
// iteration solves once; the arm's 3 x 3 took about 800 instructions a
// solve that way, 130 so). The operations are Eigen's, in its order there
// (the product summed a row at a time, then subtracted; the substitutions a
// column at a time, as in one of Eigen's panels of 8), so the rounding is
// the same. Larger (the 64-part beam's), Eigen's vectorised kernels win.
// W, K: the sizes when known at compile time (the loops unrolled: the
// common small mechanism), else 0.
constexpr size_t kWrittenOut = 8;
// Not vectorised: at a few states the vector loops' alias checks and
// remainders cost more than the scalar arithmetic.
template <size_t W, size_t K, typename Plan>
[[gnu::optimize("no-tree-vectorize")]] void schur_solve(const Plan& p, const double* b,
                                                        double* x) {
  const size_t w = W ? W : p.w, k = K ? K : p.k;
  double* r = p.r;
  double* bp = p.bp;
  double* y = p.y;
  for (size_t e = 0; e < k; ++e) bp[e] = b[p.rows[e]];
  // r = b_W - M_WP b_P
  for (size_t i = 0; i < w; ++i) {
    double sum = 0;
    for (size_t e = 0; e < k; ++e) sum += p.mwp[e * w + i] * bp[e];
    r[i] = b[p.kept[i]] - sum;
  }
  // S x_W = r by P S = L U: y = P r, then L and U by substitution.
  for (size_t i = 0; i < w; ++i) y[p.perm[i]] = r[i];
  for (size_t j = 0; j < w; ++j) {
    const double yj = y[j];
    const double* col = p.lu + j * w;
    for (size_t i = j + 1; i < w; ++i) y[i] -= yj * col[i];
  }
  for (size_t j = w; j-- > 0;) {
    const double* col = p.lu + j * w;
    y[j] /= col[j];
    const double yj = y[j];
    for (size_t i = 0; i < j; ++i) y[i] -= yj * col[i];
  }
  for (size_t i = 0; i < w; ++i) x[p.kept[i]] = y[i];
  // x_p = b_p - M_pv x_v
  for (size_t e = 0; e < k; ++e) x[p.rows[e]] = bp[e] - p.coupling[e] * x[p.partners[e]];
}

}  // namespace

SecondOrderLu::Status SecondOrderLu::factor(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                                            double gamma, long& singular_column) {
  const Eigen::Ref<const Eigen::MatrixXd>& J = jacobian;
  // The pattern of df/dy is the model's, so the rows found in one matrix
  // usually hold in the next; confirming them costs a pass over their rows.
  // When they do not (an entry that was zero by chance at the first point),
  // they are looked for again in this one.
  structured_now_ = !rows_.empty() && pattern_holds(J);
  if (!structured_now_) {
    set_rows(find_second_order_rows(J), static_cast<int>(J.rows()));
    structured_now_ = !rows_.empty();
  }
  if (!structured_now_) {
    ++whole_count_;
    whole_ = -gamma * J;
    whole_.diagonal().array() += 1;
    whole_lu_.compute(whole_);
    const auto u = whole_lu_.matrixLU().diagonal();
    for (Eigen::Index j = 0; j < u.size(); ++j)
      if (u(j) == 0) {
        singular_column = j + 1;
        return Status::Singular;
      }
    return Status::Ok;
  }
  ++structured_;
  described_kept_ = kept_.size();
  described_rows_ = rows_.rows.size();
  const auto w = static_cast<Eigen::Index>(kept_.size());
  // S = M_WW - M_WP M_PW, with M = I - gamma J.
  for (Eigen::Index c = 0; c < w; ++c) {
    const int col = kept_[static_cast<size_t>(c)];
    for (Eigen::Index r = 0; r < w; ++r) schur_(r, c) = -gamma * J(kept_[static_cast<size_t>(r)], col);
    schur_(c, c) += 1;
  }
  for (size_t k = 0; k < rows_.rows.size(); ++k) {
    const int p = rows_.rows[k], v = rows_.partners[k];
    const auto e = static_cast<Eigen::Index>(k);
    coupling_(e) = -gamma * J(p, v);
    for (Eigen::Index r = 0; r < w; ++r)
      eliminated_columns_(r, e) = -gamma * J(kept_[static_cast<size_t>(r)], p);
    // Row p's one entry outside P is in column v.
    schur_.col(kept_index_[static_cast<size_t>(v)]) -= eliminated_columns_.col(e) * coupling_(e);
  }
  schur_lu_.compute(schur_);
  plan_ = {kept_.size(),
           rows_.rows.size(),
           kept_.data(),
           rows_.rows.data(),
           rows_.partners.data(),
           schur_lu_.permutationP().indices().data(),
           eliminated_columns_.data(),
           schur_lu_.matrixLU().data(),
           coupling_.data(),
           r_.data(),
           b_eliminated_.data(),
           x_kept_.data()};
  plan_.written_out = nullptr;
  if (plan_.w <= kWrittenOut) {
    plan_.written_out = schur_solve<0, 0, Plan>;
    // Positions and velocities of 1 to 4 joints (k = w) unrolled.
    if (plan_.w == plan_.k) switch (plan_.w) {
        case 1: plan_.written_out = schur_solve<1, 1, Plan>; break;
        case 2: plan_.written_out = schur_solve<2, 2, Plan>; break;
        case 3: plan_.written_out = schur_solve<3, 3, Plan>; break;
        case 4: plan_.written_out = schur_solve<4, 4, Plan>; break;
        default: break;
      }
  }
  const auto u = schur_lu_.matrixLU().diagonal();
  for (Eigen::Index j = 0; j < u.size(); ++j)
    if (u(j) == 0) {
      singular_column = kept_[static_cast<size_t>(j)] + 1;
      return Status::Singular;
    }
  return Status::Ok;
}


void SecondOrderLu::solve(const double* b, double* x) const {
  if (!structured_now_) {
    const auto n = static_cast<Eigen::Index>(whole_lu_.rows());
    Eigen::Map<Eigen::VectorXd>(x, n) = whole_lu_.solve(Eigen::Map<const Eigen::VectorXd>(b, n));
    return;
  }
  if (plan_.written_out) return plan_.written_out(plan_, b, x);
  // Larger, Eigen's blocked and vectorised product and substitutions.
  const auto w = static_cast<Eigen::Index>(kept_.size());
  // r = b_W - M_WP b_P
  for (Eigen::Index r = 0; r < w; ++r) r_(r) = b[kept_[static_cast<size_t>(r)]];
  for (size_t k = 0; k < rows_.rows.size(); ++k) b_eliminated_(static_cast<Eigen::Index>(k)) = b[rows_.rows[k]];
  r_.noalias() -= eliminated_columns_ * b_eliminated_;
  x_kept_ = schur_lu_.solve(r_);
  for (Eigen::Index r = 0; r < w; ++r) x[kept_[static_cast<size_t>(r)]] = x_kept_(r);
  // x_p = b_p - M_pv x_v
  for (size_t k = 0; k < rows_.rows.size(); ++k)
    x[rows_.rows[k]] = b_eliminated_(static_cast<Eigen::Index>(k)) -
                       coupling_(static_cast<Eigen::Index>(k)) * x[rows_.partners[k]];
}

std::string SecondOrderLu::describe() const {
  if (structured_ == 0) return "";
  std::string s = "LU of the " + std::to_string(described_kept_) + "-state Schur complement (" +
                  std::to_string(described_rows_) + " eliminated)";
  if (whole_count_ > 0)
    s += "; " + std::to_string(whole_count_) + " of " + std::to_string(whole_count_ + structured_) +
         " factorisations whole";
  return s;
}

}  // namespace clyde::interp
