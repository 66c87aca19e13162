#include "interpreter/compile/sorter.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace clyde::interp {

SortResult topological_sort(const std::vector<std::vector<int>>& deps) {
  const int n = static_cast<int>(deps.size());
  std::vector<int> pending(n, 0);
  std::vector<std::vector<int>> feeds(n);
  for (int i = 0; i < n; ++i) {
    for (int d : deps[i]) {
      feeds[d].push_back(i);
      ++pending[i];
    }
  }
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int i = 0; i < n; ++i)
    if (pending[i] == 0) ready.push(i);
  SortResult r;
  while (!ready.empty()) {
    const int i = ready.top();
    ready.pop();
    r.order.push_back(i);
    for (int j : feeds[i])
      if (--pending[j] == 0) ready.push(j);
  }
  if (static_cast<int>(r.order.size()) == n) return r;

  // Every node left waits on another node left: walking dependencies from
  // the first of them must come back to a node already seen.
  int start = 0;
  while (pending[start] == 0) ++start;
  std::vector<int> position(n, -1), path;
  int node = start;
  while (position[node] < 0) {
    position[node] = static_cast<int>(path.size());
    path.push_back(node);
    for (int d : deps[node])
      if (pending[d] > 0) {
        node = d;
        break;
      }
  }
  // path[position[node]..] is the cycle, each node depending on the next;
  // reversed, each feeds the next.
  r.cycle.assign(path.begin() + position[node], path.end());
  std::reverse(r.cycle.begin(), r.cycle.end());
  // Start the report at the statement that comes first in the source.
  std::rotate(r.cycle.begin(), std::min_element(r.cycle.begin(), r.cycle.end()), r.cycle.end());
  return r;
}

}  // namespace clyde::interp
