#include "interpreter/compile/schedule.hpp"

#include <string>
#include <unordered_map>

#include "interpreter/compile/sorter.hpp"

namespace clyde::interp {
namespace {

// "algebraic loop: x -> y -> x (sys.t:3, :4)", with advice.
void report_loop(const Model& m, const std::vector<int>& group, const std::vector<int>& cycle,
                 Diagnostics& diags) {
  auto sys = [&](int s) -> const CheckedSystem& { return *m.systems()[s]; };
  std::string chain, places;
  std::string last_file;
  for (size_t i = 0; i <= cycle.size(); ++i) {
    const Statement& st = m.statements()[group[cycle[i % cycle.size()]]];
    if (i) chain += " -> ";
    chain += st.variable >= 0 ? m.display_name(st.variable) : sys(st.system).name;
    if (i == cycle.size()) break;
    if (i) places += ", ";
    if (!st.ast) {
      places += "block " + sys(st.system).name;
      last_file.clear();
      continue;
    }
    const Source& src = *sys(st.system).source;
    const int line = src.locate(st.ast->offset).line;
    places += (src.name() == last_file ? std::string() : src.name()) + ":" + std::to_string(line);
    last_file = src.name();
  }
  const Statement& first = m.statements()[group[cycle[0]]];
  const uint32_t offset = first.ast ? first.ast->target.name.offset : 0;
  const uint32_t length = first.ast ? first.ast->target.name.length() : 1;
  auto& e = diags.error(sys(first.system).source, offset,
                        "algebraic loop: " + chain + " (" + places + ")", length);
  diags.note(e, nullptr, 0,
             "each of these needs the one before it at the same instant, with no state in "
             "between; break the loop with a state (e.g. a fast first-order lag) or solve "
             "it by hand");
}

// Appends the statements of `group` to `order`, sorted; false after a loop.
bool sort_group(const Model& m, const std::vector<std::vector<uint32_t>>& reads,
                const std::vector<int>& group, std::vector<int>& order, Diagnostics& diags) {
  std::unordered_map<uint32_t, int> writer;  // slot -> position in group
  for (size_t g = 0; g < group.size(); ++g)
    for (uint32_t w : m.statements()[group[g]].writes) writer[w] = static_cast<int>(g);
  std::vector<std::vector<int>> deps(group.size());
  for (size_t g = 0; g < group.size(); ++g)
    for (uint32_t slot : reads[group[g]])
      if (auto it = writer.find(slot); it != writer.end()) deps[g].push_back(it->second);
  SortResult r = topological_sort(deps);
  if (!r.cycle.empty()) {
    report_loop(m, group, r.cycle, diags);
    return false;
  }
  for (int g : r.order) order.push_back(group[g]);
  return true;
}

}  // namespace

std::optional<Schedule> schedule(const Model& m, const std::vector<std::vector<uint32_t>>& reads,
                                 Diagnostics& diags) {
  std::vector<int> initial, dynamic;
  for (size_t i = 0; i < m.statements().size(); ++i)
    (m.statements()[i].initial ? initial : dynamic).push_back(static_cast<int>(i));
  Schedule s;
  if (!sort_group(m, reads, initial, s.initial, diags)) return std::nullopt;
  if (!sort_group(m, reads, dynamic, s.dynamic, diags)) return std::nullopt;
  return s;
}

}  // namespace clyde::interp
