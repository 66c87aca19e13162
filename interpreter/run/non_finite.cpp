#include "interpreter/run/non_finite.hpp"

#include <cmath>
#include <string>

#include "interpreter/check/checked_system.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "interpreter/text/number_format.hpp"

namespace clyde::interp {
namespace {

constexpr size_t kMaxNotes = 3;

}  // namespace

std::vector<Diagnostic> non_finite_notes(const Model& m, const std::vector<double>& slots) {
  std::vector<Diagnostic> notes;
  for (int i : m.order()) {
    const Statement& st = m.statements()[i];
    if (!st.ast) {  // a block unit: name what it wrote
      std::string bad;
      for (uint32_t w : st.writes)
        if (!std::isfinite(slots[w]))
          for (int v : m.variables_in_slot(w))
            if (m.variables()[v].system == st.system)
              bad += (bad.empty() ? "" : ", ") + m.qualified_name(v) + " = " + format_number(slots[w], kMessageDigits);
      if (bad.empty()) continue;
      Diagnostic n;
      n.severity = Severity::Note;
      n.message = "the block " + m.systems()[st.system]->name + " computed " + bad;
      notes.push_back(n);
      if (notes.size() >= kMaxNotes) break;
      continue;
    }
    if (std::isfinite(slots[st.target])) continue;
    const CheckedSystem& sys = *m.systems()[st.system];
    auto variable_of = [&](const ast::Ref& r) {
      return r.system ? m.find_variable(r.name.key, m.find_system(r.system->key))
                      : m.find_variable(r.name.key, st.system);
    };
    std::string operands;
    for_each_ref(st.ast->value, [&](const ast::Ref& r) {
      const int v = variable_of(r);
      if (v < 0) return;
      const std::string item = r.name.text + " = " + format_number(slots[m.variables()[v].slot], kMessageDigits);
      if (operands.find(item) == std::string::npos)
        operands += (operands.empty() ? "" : ", ") + item;
    });
    // The operation that made the value, evaluated again from the slots.
    const std::string part = non_finite_part(
        st.ast->value, sys.source, [&](const ast::Ref& r, Diagnostics&) -> std::optional<double> {
          const int v = variable_of(r);
          if (v < 0) return std::nullopt;
          return slots[m.variables()[v].slot];
        });
    Diagnostic n;
    n.severity = Severity::Note;
    n.source = sys.source;
    n.offset = st.ast->target.name.offset;
    n.length = st.ast->target.name.length();
    n.message = m.qualified_name(st.variable) + " = " + format_number(slots[st.target], kMessageDigits) +
                (part.empty() ? "" : ": " + part) +
                (operands.empty() ? "" : " (with " + operands + ")");
    notes.push_back(n);
    if (notes.size() >= kMaxNotes) break;
  }
  return notes;
}

}  // namespace clyde::interp
