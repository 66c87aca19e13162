// ModelOde's Jacobian for the implicit solvers: df/dy by the dual tape.
#include "interpreter/run/model_ode.hpp"

#include <algorithm>

#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

int ModelOde::jacobian(double t, const double* y, const JacobianView& out) {
  ++jacobian_calls;
  if (interrupt_ && interrupt_->load(std::memory_order_relaxed)) return -1;
  load(t, y);
  const std::vector<uint32_t>& states = m_.state_slots();
  const int n = static_cast<int>(states.size());
  const bool band = out.lower >= 0;
  // Curtis, Powell and Reed: columns j and j + w with w = ml + mu + 1 have
  // no row in common within the band, so one direction seeding every w-th
  // state gives w columns at once; ml + mu + 1 directions give the matrix.
  const int width = band ? std::min(n, out.lower + out.upper + 1) : n;
  if (groups_for_ != width) {
    groups_.assign(static_cast<size_t>(width), {});
    for (int j = 0; j < n; ++j) groups_[static_cast<size_t>(j % width)].push_back(states[static_cast<size_t>(j)]);
    groups_for_ = width;
  }
  engine_.directional(st_.slots.data(), st_.modes.data(), groups_, m_.derivative_slots(),
                      {.per_run = false, .rhs = true, .rest = false}, compressed_);
  differenced_blocks_ = engine_.differenced_blocks();
  bool finite = true;
  for (int j = 0; j < n; ++j) {
    const int g = j % width;
    const int i0 = band ? std::max(0, j - out.upper) : 0;
    const int i1 = band ? std::min(n - 1, j + out.lower) : n - 1;
    for (int i = i0; i <= i1; ++i) {
      const double v = compressed_(i, g);
      finite = finite && std::isfinite(v);
      out(i, j) = v;
    }
  }
  return finite ? 0 : 1;
}

std::string ModelOde::jacobian_method() const {
  std::string s = "automatic differentiation of the tapes";
  if (differenced_blocks_.empty()) return s;
  std::vector<std::string> names;
  for (int b : differenced_blocks_)
    names.push_back(m_.systems()[static_cast<size_t>(m_.blocks()[static_cast<size_t>(b)].system)]->name);
  return s + " (one-sided differences for block " + join(names, ", ") + ")";
}

}  // namespace clyde::interp
