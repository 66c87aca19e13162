#include "interpreter/compile/rhs_marking.hpp"

#include <unordered_map>

namespace clyde::interp {

std::vector<char> mark_rhs(const Model& m, const std::vector<std::vector<uint32_t>>& reads,
                           const std::vector<uint32_t>& condition_reads) {
  std::vector<char> in_rhs(m.statements().size(), 0);
  std::unordered_map<uint32_t, int> writer;
  for (int i : m.order())
    for (uint32_t w : m.statements()[i].writes) writer[w] = i;
  std::vector<uint32_t> work(m.derivative_slots().begin(), m.derivative_slots().end());
  work.insert(work.end(), condition_reads.begin(), condition_reads.end());
  while (!work.empty()) {
    const uint32_t slot = work.back();
    work.pop_back();
    auto it = writer.find(slot);
    if (it == writer.end()) continue;
    const int i = it->second;
    if (in_rhs[i] || m.statements()[i].discrete >= 0) continue;
    in_rhs[i] = 1;
    work.insert(work.end(), reads[i].begin(), reads[i].end());
  }
  return in_rhs;
}

}  // namespace clyde::interp
