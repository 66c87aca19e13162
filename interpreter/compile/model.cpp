#include "interpreter/compile/model.hpp"

#include <sstream>

namespace clyde::interp {

int Model::find_system(std::string_view key) const {
  for (size_t i = 0; i < systems_.size(); ++i)
    if (systems_[i]->key == key) return static_cast<int>(i);
  return -1;
}

std::vector<int> Model::find_variables(std::string_view key) const {
  std::vector<int> out;
  for (size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].key == key) out.push_back(static_cast<int>(i));
  return out;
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
  const std::vector<int> meant = resolve_name(variables_[variable].key);
  return meant.size() == 1 && meant[0] == variable ? variables_[variable].name
                                                    : qualified_name(variable);
}

std::string Model::statement_place(int statement) const {
  const Statement& s = statements_[statement];
  if (!s.ast) return "block " + systems_[s.system]->name + ", unit " + std::to_string(s.unit);
  return place(*systems_[s.system]->source, s.ast->offset);
}

std::string Model::sorted_listing() const {
  std::ostringstream out;
  auto text = [&](const Statement& s) {
    if (!s.ast) {
      std::string written;
      for (uint32_t w : s.writes)
        for (size_t v = 0; v < variables_.size(); ++v)
          if (variables_[v].slot == w && variables_[v].system == s.system)
            written += (written.empty() ? "" : " ") + variables_[v].name;
      return systems_[s.system]->name + ": " + written;
    }
    const Source& src = *systems_[s.system]->source;
    const ast::Expr& e = s.ast->value;
    std::string expr = src.text().substr(e.offset, e.end - e.offset);
    // Continued lines are shown on one line.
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
    return qualified_name(s.variable) + " = " + flat;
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
