#include "interpreter/compile/model.hpp"

#include <sstream>

#include "interpreter/compile/sorter.hpp"
#include "interpreter/text/suggest.hpp"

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

// Builds a Model from checked systems: slots, connections, sorting, tapes.
class ModelBuilder {
 public:
  ModelBuilder(std::vector<CheckedSystemPtr> systems, Diagnostics& diags) : diags_(diags) {
    m_ = std::make_shared<Model>();
    m_->systems_ = std::move(systems);
  }

  std::shared_ptr<const Model> build() {
    const size_t before = diags_.size();
    unique_system_names();
    if (diags_.size() != before) return nullptr;
    allocate_variables();
    collect_statements();
    unconnected_inputs();
    resolve_reads();
    if (diags_.size() != before) return nullptr;
    if (!sort()) return nullptr;
    compile();
    return m_;
  }

 private:
  const CheckedSystem& sys(int s) const { return *m_->systems_[s]; }

  std::vector<std::string> system_names() const {
    std::vector<std::string> out;
    for (const auto& s : m_->systems_) out.push_back(s->name);
    return out;
  }

  void unique_system_names() {
    auto offset = [&](size_t i) { return sys(i).ast ? sys(i).ast->name.offset : 0u; };
    for (size_t i = 0; i < m_->systems_.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (sys(i).key == sys(j).key) {
          diags_.error(sys(i).source, offset(i),
                       "a second system named '" + sys(i).name + "' (the first is " +
                           (sys(j).ast ? "at " + place(*sys(j).source, offset(j))
                                       : sys(j).source->name()) +
                           "); name one of them in syst as NAME=...",
                       static_cast<uint32_t>(sys(i).name.size()));
        }
  }

  static Variability initial_variability(VarKind k) {
    switch (k) {
      case VarKind::Parameter: return Variability::Run;
      default: return Variability::Dynamic;
    }
  }

  void allocate_variables() {
    bool have_time = false;
    m_->system_vars_.resize(m_->systems_.size());
    for (size_t s = 0; s < m_->systems_.size(); ++s) {
      const CheckedSystem& cs = sys(static_cast<int>(s));
      for (size_t v = 0; v < cs.vars.size(); ++v) {
        const Variable& var = cs.vars[v];
        ModelVariable mv;
        mv.name = var.name;
        mv.key = var.key;
        mv.system = static_cast<int>(s);
        mv.var = static_cast<int>(v);
        mv.kind = var.kind;
        mv.output = var.output;
        mv.default_value = var.value.value_or(0.0);
        if (var.kind == VarKind::Time) {
          if (!have_time) {
            m_->time_slot_ = slots_.add(0.0, Variability::Dynamic);
            have_time = true;
          }
          mv.slot = m_->time_slot_;
        } else {
          mv.slot = slots_.add(mv.default_value, initial_variability(var.kind));
        }
        m_->system_vars_[s].push_back(static_cast<int>(m_->variables_.size()));
        m_->variables_.push_back(mv);
      }
    }
    if (!have_time) m_->time_slot_ = slots_.add(0.0, Variability::Dynamic);

    for (size_t s = 0; s < m_->systems_.size(); ++s) {
      const CheckedSystem& cs = sys(static_cast<int>(s));
      if (cs.kind == ast::SystemKind::Continuous) {
        for (int st : cs.states) {
          m_->state_vars_.push_back(m_->system_vars_[s][st]);
          m_->state_slots_.push_back(slot_of(static_cast<int>(s), st));
          m_->derivative_slots_.push_back(slot_of(static_cast<int>(s), cs.vars[st].paired));
        }
      } else if (cs.kind == ast::SystemKind::Discrete) {
        DiscreteSystem d;
        d.system = static_cast<int>(s);
        for (int st : cs.states) {
          m_->discrete_vars_.push_back(m_->system_vars_[s][st]);
          d.states.push_back(slot_of(static_cast<int>(s), st));
          d.next.push_back(slot_of(static_cast<int>(s), cs.vars[st].paired));
        }
        d.tsamp = slot_of(static_cast<int>(s), cs.tsamp_var);
        discrete_index_[s] = static_cast<int>(m_->discrete_.size());
        m_->discrete_.push_back(d);
      }
    }
  }

  uint32_t slot_of(int system, int var) const {
    return m_->variables_[m_->system_vars_[system][var]].slot;
  }

  int discrete_of(int system) const {
    auto it = discrete_index_.find(system);
    return it == discrete_index_.end() ? -1 : it->second;
  }

  void add_statement(int s, const ast::Assignment* a, int variable, bool initial) {
    Statement st;
    st.system = s;
    st.ast = a;
    st.variable = variable;
    st.target = m_->variables_[variable].slot;
    st.writes = {st.target};
    st.discrete = discrete_of(s);
    st.initial = initial;
    m_->statements_.push_back(st);
  }

  // Each unit of a native block is a statement writing several slots.
  void add_block(int s) {
    const CheckedSystem& cs = sys(s);
    BlockInstance bi;  // its slots are bound once connections have aliased inputs
    bi.block = cs.block;
    bi.system = s;
    const int b = static_cast<int>(m_->blocks_.size());
    m_->blocks_.push_back(std::move(bi));
    const auto& units = cs.block->units();
    for (size_t u = 0; u < units.size(); ++u) {
      Statement st;
      st.system = s;
      st.block = b;
      st.unit = static_cast<int>(u);
      for (int w : units[u].writes) st.writes.push_back(slot_of(s, w));
      st.target = st.writes.empty() ? 0 : st.writes[0];
      st.variable = units[u].writes.empty() ? -1 : m_->system_vars_[s][units[u].writes[0]];
      m_->statements_.push_back(st);
    }
  }

  void bind_block_slots() {
    for (BlockInstance& bi : m_->blocks_) {
      bi.slots.clear();
      for (size_t v = 0; v < sys(bi.system).vars.size(); ++v)
        bi.slots.push_back(slot_of(bi.system, static_cast<int>(v)));
    }
  }

  // The variable `ref` names from a connecting system (x[sys]); reports and
  // returns -1 when there is none.
  int resolve_qualified(const CheckedSystem& from, const ast::Ref& ref, bool report = true) {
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

  void collect_statements() {
    for (size_t si = 0; si < m_->systems_.size(); ++si) {
      const int s = static_cast<int>(si);
      const CheckedSystem& cs = sys(s);
      if (cs.block) {
        add_block(s);
        continue;
      }
      for (const ast::Assignment* a : cs.initial)
        add_statement(s, a, m_->system_vars_[s][cs.find(a->target.name.key)], true);
      for (const ast::Assignment* a : cs.dynamic)
        add_statement(s, a, m_->system_vars_[s][cs.find(a->target.name.key)], false);
      for (const ast::Assignment* a : cs.connections) {
        const int v = resolve_qualified(cs, a->target);
        if (v < 0) continue;
        ModelVariable& mv = m_->variables_[v];
        if (mv.kind != VarKind::Input) {
          diags_.error(cs.source, a->target.name.offset,
                       "'" + m_->qualified_name(v) + "' is " + article(kind_name(mv.kind)) +
                           ", not an input; a connecting system assigns inputs only",
                       a->target.name.length());
          continue;
        }
        if (auto it = connection_of_.find(v); it != connection_of_.end()) {
          diags_.error(cs.source, a->target.name.offset,
                       "the input '" + m_->qualified_name(v) + "' is connected twice (first at " +
                           place(*sys(it->second.first).source, it->second.second->offset) + ")",
                       a->target.name.length());
          continue;
        }
        connection_of_[v] = {s, a};
        mv.connected = true;
        pending_connections_.push_back({s, a, v});
      }
    }
    alias_plain_connections();
  }

  // A connection that only copies a variable (theta1[MQValue] =
  // theta1[ThreeLinkSys]) makes the input share the variable's slot, so it
  // costs nothing at run time. A ring of such copies is left as statements,
  // for the sorter to report as an algebraic loop.
  void alias_plain_connections() {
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

  static std::string article(std::string_view noun) {
    const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
    return std::string(vowel ? "an " : "a ") + std::string(noun);
  }

  void unconnected_inputs() {
    for (size_t i = 0; i < m_->variables_.size(); ++i) {
      ModelVariable& mv = m_->variables_[i];
      if (mv.kind != VarKind::Input || mv.connected) continue;
      const CheckedSystem& cs = sys(mv.system);
      const Variable& var = cs.vars[mv.var];
      if (var.value) {
        // A free input (ModelVariable::free_input) is fixed for a run.
        slots_.variability(mv.slot) = Variability::Run;
        continue;
      }
      auto& e = diags_.error(cs.source, var.offset,
                             "the input '" + mv.name + "' of " + cs.kind_text() +
                                 " is not connected and has no default",
                             static_cast<uint32_t>(mv.name.size()));
      diags_.note(e, nullptr, 0,
                  "connect it in a CONNECTING SYSTEM ('" + mv.name + "[" + cs.name +
                      "] = ...') or give it a default ('" + mv.name + ": 0')");
    }
  }

  // The slot a reference inside statement `st` reads (-1 after an error).
  int64_t slot_for(const Statement& st, const ast::Ref& r) {
    const CheckedSystem& cs = sys(st.system);
    if (r.system) {
      const int v = resolve_qualified(cs, r);
      return v < 0 ? -1 : m_->variables_[v].slot;
    }
    const int v = cs.find(r.name.key);
    return v < 0 ? -1 : slot_of(st.system, v);  // -1: a built-in constant
  }

  void resolve_reads() {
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

  bool sort_group(const std::vector<int>& group, std::vector<int>& order) {
    std::unordered_map<uint32_t, int> writer;  // slot -> position in group
    for (size_t g = 0; g < group.size(); ++g)
      for (uint32_t w : m_->statements_[group[g]].writes) writer[w] = static_cast<int>(g);
    std::vector<std::vector<int>> deps(group.size());
    for (size_t g = 0; g < group.size(); ++g)
      for (uint32_t slot : reads_[group[g]])
        if (auto it = writer.find(slot); it != writer.end()) deps[g].push_back(it->second);
    SortResult r = topological_sort(deps);
    if (!r.cycle.empty()) {
      report_loop(group, r.cycle);
      return false;
    }
    for (int g : r.order) order.push_back(group[g]);
    return true;
  }

  void report_loop(const std::vector<int>& group, const std::vector<int>& cycle) {
    std::string chain, places;
    std::string last_file;
    for (size_t i = 0; i <= cycle.size(); ++i) {
      const Statement& st = m_->statements_[group[cycle[i % cycle.size()]]];
      if (i) chain += " -> ";
      chain += st.variable >= 0 ? m_->display_name(st.variable) : sys(st.system).name;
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
    const Statement& first = m_->statements_[group[cycle[0]]];
    const uint32_t offset = first.ast ? first.ast->target.name.offset : 0;
    const uint32_t length = first.ast ? first.ast->target.name.length() : 1;
    auto& e = diags_.error(sys(first.system).source, offset,
                           "algebraic loop: " + chain + " (" + places + ")", length);
    diags_.note(e, nullptr, 0,
                "each of these needs the one before it at the same instant, with no state in "
                "between; break the loop with a state (e.g. a fast first-order lag) or solve "
                "it by hand");
  }

  bool sort() {
    std::vector<int> initial, dynamic;
    for (size_t i = 0; i < m_->statements_.size(); ++i)
      (m_->statements_[i].initial ? initial : dynamic).push_back(static_cast<int>(i));
    if (!sort_group(initial, initial_order_)) return false;
    return sort_group(dynamic, m_->order_);
  }

  // Statements the derivatives need, through continuous statements only
  // (discrete outputs are held between samples).
  void mark_rhs() {
    m_->in_rhs_.assign(m_->statements_.size(), 0);
    std::unordered_map<uint32_t, int> writer;
    for (int i : m_->order_)
      for (uint32_t w : m_->statements_[i].writes) writer[w] = i;
    std::vector<uint32_t> work(m_->derivative_slots_.begin(), m_->derivative_slots_.end());
    while (!work.empty()) {
      const uint32_t slot = work.back();
      work.pop_back();
      auto it = writer.find(slot);
      if (it == writer.end()) continue;
      const int i = it->second;
      if (m_->in_rhs_[i] || m_->statements_[i].discrete >= 0) continue;
      m_->in_rhs_[i] = 1;
      work.insert(work.end(), reads_[i].begin(), reads_[i].end());
    }
  }

  void compile() {
    mark_rhs();
    Compiler c(slots_);
    std::vector<int> call_of(m_->statements_.size(), -1);
    for (size_t i = 0; i < m_->statements_.size(); ++i) {
      const Statement& st = m_->statements_[i];
      if (st.ast) continue;
      BlockInstance& bi = m_->blocks_[st.block];
      call_of[i] = static_cast<int>(m_->calls_.size());
      m_->calls_.push_back({bi.block.get(), st.unit, bi.slots.data()});
    }
    auto assign = [&](int i) {
      const Statement& st = m_->statements_[i];
      if (!st.ast) {
        c.call(static_cast<uint32_t>(call_of[i]), st.writes);
        return;
      }
      Compiler::Resolve resolve = [&](const ast::Ref& r) {
        return static_cast<uint32_t>(slot_for(st, r));
      };
      c.assign(st.target, st.ast->value, resolve, static_cast<uint32_t>(i));
    };
    c.begin_initial();
    for (int i : initial_order_) assign(i);

    c.begin(true);
    for (int i : m_->order_)
      if (m_->in_rhs_[i]) assign(i);
    m_->rhs_ = c.finish();

    c.begin(false);
    for (int i : m_->order_)
      if (!m_->in_rhs_[i] && m_->statements_[i].discrete < 0) assign(i);
    m_->rest_ = c.finish();

    // The event program: every statement in global order, one segment per
    // run of statements of the same kind.
    for (size_t k = 0; k < m_->order_.size();) {
      const int d = m_->statements_[m_->order_[k]].discrete;
      c.begin(false);
      while (k < m_->order_.size() && m_->statements_[m_->order_[k]].discrete == d) assign(m_->order_[k++]);
      m_->events_.push_back({d, c.finish()});
    }
    m_->per_run_ = c.take_per_run();
    for (Tape* t : {&m_->per_run_, &m_->rhs_, &m_->rest_}) t->calls = &m_->calls_;
    for (EventSegment& seg : m_->events_) seg.tape.calls = &m_->calls_;
    m_->modes_ = c.modes();
    m_->n_roots_ = c.root_count();
    m_->initial_slots_ = slots_.initial_values();
  }

  Diagnostics& diags_;
  std::shared_ptr<Model> m_;
  SlotTable slots_;
  std::unordered_map<size_t, int> discrete_index_;
  std::unordered_map<int, std::pair<int, const ast::Assignment*>> connection_of_;
  struct PendingConnection {
    int system;
    const ast::Assignment* ast;
    int input;
  };
  std::vector<PendingConnection> pending_connections_;
  std::vector<std::vector<uint32_t>> reads_;
  std::vector<int> initial_order_;
};

std::shared_ptr<const Model> Model::assemble(std::vector<CheckedSystemPtr> systems,
                                             Diagnostics& diags) {
  ModelBuilder b(std::move(systems), diags);
  return b.build();
}

}  // namespace clyde::interp
