// Wiring between systems: a connecting system's assignments to inputs
// (u[sys] = ...), the names x[sys] they read, and, for every statement, the
// slots it reads once plain connections have become shared slots.
#include "interpreter/compile/model_builder.hpp"

#include "interpreter/text/suggest.hpp"

namespace clyde::interp {
namespace {

std::string article(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + std::string(noun);
}

}  // namespace

// Connection `a` of connecting system `s`, checked: it must assign an input,
// and only once.
void ModelBuilder::connect(int s, const ast::Assignment* a) {
  const CheckedSystem& cs = sys(s);
  const int v = resolve_qualified(cs, a->target);
  if (v < 0) return;
  ModelVariable& mv = m_->variables_[v];
  if (mv.kind != VarKind::Input) {
    diags_.error(cs.source, a->target.name.offset,
                 "'" + m_->qualified_name(v) + "' is " + article(kind_name(mv.kind)) +
                     ", not an input; a connecting system assigns inputs only",
                 a->target.name.length());
    return;
  }
  if (auto it = connection_of_.find(v); it != connection_of_.end()) {
    diags_.error(cs.source, a->target.name.offset,
                 "the input '" + m_->qualified_name(v) + "' is connected twice (first at " +
                     place(*sys(it->second.first).source, it->second.second->offset) + ")",
                 a->target.name.length());
    return;
  }
  connection_of_[v] = {s, a};
  mv.connected = true;
  pending_connections_.push_back({s, a, v});
}

// A connection that only copies a variable (theta1[MQValue] =
// theta1[ThreeLinkSys]) makes the input share the variable's slot, so it
// costs nothing at run time. A ring of such copies is left as statements,
// for the sorter to report as an algebraic loop.
void ModelBuilder::alias_plain_connections() {
  std::unordered_map<int, int> source_of;  // input variable -> variable it copies
  for (const PendingConnection& c : pending_connections_) {
    const auto* ref = std::get_if<ast::Ref>(&c.ast->value.node);
    if (!ref) continue;
    const int src = ref->system ? resolve_qualified(sys(c.system), *ref, false)
                                : (sys(c.system).find(ref->name.key) < 0
                                       ? -1
                                       : m_->system_vars_[c.system][sys(c.system).find(ref->name.key)]);
    if (src >= 0) source_of[c.input] = src;
  }
  for (const PendingConnection& c : pending_connections_) {
    int v = c.input;
    size_t steps = 0;
    while (source_of.count(v) && steps++ <= source_of.size()) v = source_of.at(v);
    if (source_of.count(c.input) && !source_of.count(v)) {
      m_->variables_[c.input].slot = m_->variables_[v].slot;
      continue;
    }
    add_statement(c.system, c.ast, c.input, false);
  }
}

// The variable `ref` names from a connecting system (x[sys]); reports and
// returns -1 when there is none.
int ModelBuilder::resolve_qualified(const CheckedSystem& from, const ast::Ref& ref, bool report) {
  const ast::Name& sn = *ref.system;
  const int s = m_->find_system(sn.key);
  if (!report) return s < 0 || sys(s).kind == ast::SystemKind::Connecting ? -1 : m_->find_variable(ref.name.key, s);
  if (s < 0) {
    auto& e = diags_.error(from.source, sn.offset,
                           "no system named '" + sn.text + "'" + did_you_mean(sn.text, system_names()),
                           sn.length());
    diags_.note(e, nullptr, 0, "loaded: " + join(system_names()));
    return -1;
  }
  if (sys(s).kind == ast::SystemKind::Connecting) {
    diags_.error(from.source, sn.offset,
                 "'" + sn.text + "' is a connecting system; name variables of the systems it connects",
                 sn.length());
    return -1;
  }
  const int v = m_->find_variable(ref.name.key, s);
  if (v < 0) {
    std::vector<std::string> names;
    for (const Variable& var : sys(s).vars) names.push_back(var.name);
    diags_.error(from.source, ref.name.offset,
                 sys(s).name + " has no variable '" + ref.name.text + "'" +
                     did_you_mean(ref.name.text, names),
                 ref.name.length());
    return -1;
  }
  return v;
}

// The slot a reference inside statement `st` reads (-1 after an error).
int64_t ModelBuilder::slot_for(const Statement& st, const ast::Ref& r) {
  const CheckedSystem& cs = sys(st.system);
  if (r.system) {
    const int v = resolve_qualified(cs, r);
    return v < 0 ? -1 : m_->variables_[v].slot;
  }
  const int v = cs.find(r.name.key);
  return v < 0 ? -1 : slot_of(st.system, v);  // -1: a built-in constant
}

void ModelBuilder::resolve_reads() {
  reads_.resize(m_->statements_.size());
  bind_block_slots();
  for (size_t i = 0; i < m_->statements_.size(); ++i) {
    const Statement& st = m_->statements_[i];
    if (!st.ast) {
      // Block inputs read through their (possibly aliased) slots.
      const BlockInstance& bi = m_->blocks_[st.block];
      for (int r : sys(st.system).block->units()[st.unit].reads) reads_[i].push_back(bi.slots[r]);
      continue;
    }
    for_each_ref(st.ast->value, [&](const ast::Ref& r) {
      const int64_t slot = slot_for(st, r);
      if (slot >= 0) reads_[i].push_back(static_cast<uint32_t>(slot));
    });
  }
}

}  // namespace clyde::interp
