// Random vectors for tests, drawn in index order.
#pragma once

#include <Eigen/Core>

namespace clyde::test {

// N independent draws of `dist`, the first into element 0. Not
// Vector(dist(rng), dist(rng), ...): the order in which a call's arguments
// are evaluated is unspecified (GCC goes right to left, Clang left to
// right), and a test must see the same states under both compilers.
template <int N, typename Dist, typename Rng>
Eigen::Matrix<double, N, 1> draws(Dist& dist, Rng& rng) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = dist(rng);
  return v;
}

}  // namespace clyde::test
