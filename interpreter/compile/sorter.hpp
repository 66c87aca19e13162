// Dependency ordering of statements: a stable topological sort (source order
// is kept wherever dependencies allow) that returns a whole cycle when there
// is one, so that an algebraic loop can be reported variable by variable.
#pragma once

#include <vector>

namespace clyde::interp {

struct SortResult {
  std::vector<int> order;  // all nodes, each after its dependencies
  std::vector<int> cycle;  // empty, or a cycle: cycle[i] feeds cycle[i+1],
                           // and the last feeds the first
};

// deps[i]: the nodes that must come before node i.
SortResult topological_sort(const std::vector<std::vector<int>>& deps);

}  // namespace clyde::interp
