#include "interpreter/compile/model.hpp"

#include <algorithm>
#include <sstream>

namespace clyde::interp {

int Model::find_system(std::string_view key) const {
  for (size_t i = 0; i < systems_.size(); ++i)
    if (systems_[i]->key == key) return static_cast<int>(i);
  return -1;
}

void Model::index_variables() {
  by_key_.clear();
  for (size_t i = 0; i < variables_.size(); ++i)
    by_key_[variables_[i].key].push_back(static_cast<int>(i));
  // resolve_name() without its vectors: a name means one variable when one
  // of them is not a connected input (or, all being connected, one is
  // named), or when all it could mean are TIME variables (the first).
  plain_name_.assign(variables_.size(), 0);
  for (const auto& [key, vars] : by_key_) {
    int primary = 0, first_primary = -1;
    for (int v : vars)
      if (!variables_[v].connected && primary++ == 0) first_primary = v;
    const bool use_primary = primary > 0;
    bool all_time = true;
    for (int v : vars)
      if ((!use_primary || !variables_[v].connected) && variables_[v].kind != VarKind::Time)
        all_time = false;
    const size_t meant = use_primary ? static_cast<size_t>(primary) : vars.size();
    if (meant == 1 || all_time) plain_name_[use_primary ? first_primary : vars[0]] = 1;
  }
  uint32_t slots = 0;
  for (const ModelVariable& v : variables_) slots = std::max(slots, v.slot + 1);
  slot_begin_.assign(slots + 1, 0);
  for (const ModelVariable& v : variables_) ++slot_begin_[v.slot + 1];
  for (size_t s = 0; s < slots; ++s) slot_begin_[s + 1] += slot_begin_[s];
  slot_vars_.assign(variables_.size(), -1);
  std::vector<uint32_t> next(slot_begin_.begin(), slot_begin_.end() - 1);
  for (size_t i = 0; i < variables_.size(); ++i)
    slot_vars_[next[variables_[i].slot]++] = static_cast<int>(i);
}

std::vector<int> Model::find_variables(std::string_view key) const {
  auto it = by_key_.find(key);
  return it == by_key_.end() ? std::vector<int>{} : it->second;
}

std::span<const int> Model::variables_in_slot(uint32_t slot) const {
  if (slot + 1 >= slot_begin_.size()) return {};
  return std::span<const int>(slot_vars_).subspan(slot_begin_[slot],
                                                  slot_begin_[slot + 1] - slot_begin_[slot]);
}

int Model::find_variable(std::string_view key, int system) const {
  if (system < 0 || system >= static_cast<int>(systems_.size())) return -1;
  const int v = systems_[system]->find(key);
  return v < 0 ? -1 : system_vars_[system][v];
}

std::vector<int> Model::resolve_name(std::string_view key) const {
  std::vector<int> all = find_variables(key), primary;
  for (int v : all)
    if (!variables_[v].connected) primary.push_back(v);
  std::vector<int> out = primary.empty() ? all : primary;
  bool all_time = !out.empty();
  for (int v : out) all_time = all_time && variables_[v].kind == VarKind::Time;
  if (all_time) out.resize(1);
  return out;
}

std::string Model::qualified_name(int variable) const {
  const ModelVariable& v = variables_[variable];
  return v.name + "[" + systems_[v.system]->name + "]";
}

std::string Model::display_name(int variable) const {
  return plain_name_[variable] ? variables_[variable].name : qualified_name(variable);
}

std::string Model::statement_place(int statement) const {
  const Statement& s = statements_[statement];
  if (!s.ast) return "block " + systems_[s.system]->name + ", unit " + std::to_string(s.unit);
  return place(*systems_[s.system]->source, s.ast->offset);
}

namespace {

// Source text on one line: continued lines and runs of blanks become one
// blank.
std::string flat_text(const Source& src, uint32_t begin, uint32_t end) {
  const std::string expr = src.text().substr(begin, end - begin);
  std::string flat;
  bool blank = false;
  for (char c : expr) {
    const bool ws = c == '\n' || c == '\r' || c == ' ' || c == '\t';
    if (ws) {
      blank = true;
      continue;
    }
    if (blank && !flat.empty()) flat += ' ';
    blank = false;
    flat += c;
  }
  return flat;
}

}  // namespace

std::string Model::mode_description(int mode) const {
  const Mode& m = modes_[mode];
  const int system = m.when >= 0 ? whens_[m.when].system : statements_[m.where].system;
  const Source& src = *systems_[system]->source;
  const std::string text = m.text_end > m.text_offset
                               ? flat_text(src, m.text_offset, m.text_end)
                               : std::string(op_name(m.op));
  if (m.when >= 0) return text + " in the WHEN at " + place(src, whens_[m.when].ast->offset);
  const Statement& st = statements_[m.where];
  return text + " in " + qualified_name(st.variable) + " (" +
         statement_place(static_cast<int>(m.where)) + ")";
}

std::string Model::when_description(int when) const {
  const WhenEvent& w = whens_[when];
  const Source& src = *systems_[w.system]->source;
  const ast::Expr& c = w.ast->condition;
  return "WHEN " + flat_text(src, c.offset, c.end) + " (" + place(src, w.ast->offset) + ")";
}

std::string Model::switch_description(int k) const { return display_name(switches_[k].variable); }

std::string Model::sorted_listing() const {
  std::ostringstream out;
  auto text = [&](const Statement& s) {
    if (!s.ast) {
      std::string written;
      for (uint32_t w : s.writes)
        for (int v : variables_in_slot(w))
          if (variables_[v].system == s.system)
            written += (written.empty() ? "" : " ") + variables_[v].name;
      return systems_[s.system]->name + ": " + written;
    }
    const ast::Expr& e = s.ast->value;
    // Continued lines are shown on one line.
    return qualified_name(s.variable) + " = " +
           flat_text(*systems_[s.system]->source, e.offset, e.end);
  };
  for (size_t i = 0; i < statements_.size(); ++i)
    if (statements_[i].initial)
      out << "initial  " << text(statements_[i]) << "   (" << statement_place(static_cast<int>(i)) << ")\n";
  for (int i : order_) {
    const Statement& s = statements_[i];
    const char* where = s.discrete >= 0 ? "discrete" : in_rhs_[i] ? "rhs     " : "output  ";
    out << where << " " << text(s) << "   (" << statement_place(i) << ")\n";
  }
  return out.str();
}

}  // namespace clyde::interp
