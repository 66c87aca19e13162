#include "interpreter/check/checked_system.hpp"

#include <algorithm>

#include "interpreter/ops/builtins.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

int CheckedSystem::find(std::string_view k) const {
  auto it = index.find(std::string(k));
  return it == index.end() ? -1 : it->second;
}

std::string CheckedSystem::kind_text() const {
  switch (kind) {
    case ast::SystemKind::Continuous: return "CONTINUOUS SYSTEM " + name;
    case ast::SystemKind::Discrete: return "DISCRETE SYSTEM " + name;
    case ast::SystemKind::Connecting: return "CONNECTING SYSTEM " + name;
  }
  return name;
}

void for_each_ref(const ast::Expr& e, const std::function<void(const ast::Ref&)>& f) {
  std::visit(
      [&](const auto& n) {
        using T = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<T, ast::Ref>) {
          f(n);
        } else if constexpr (std::is_same_v<T, ast::Unary>) {
          for_each_ref(*n.operand, f);
        } else if constexpr (std::is_same_v<T, ast::Binary>) {
          for_each_ref(*n.lhs, f);
          for_each_ref(*n.rhs, f);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          for (const auto& a : n.args) for_each_ref(*a, f);
        } else if constexpr (std::is_same_v<T, ast::Conditional>) {
          for_each_ref(*n.condition, f);
          for_each_ref(*n.then_value, f);
          for_each_ref(*n.else_value, f);
        }
      },
      e.node);
}

namespace {

const char* decl_keyword(ast::DeclKind k) {
  switch (k) {
    case ast::DeclKind::Input: return "INPUT";
    case ast::DeclKind::Output: return "OUTPUT";
    case ast::DeclKind::State: return "STATE";
    case ast::DeclKind::Der: return "DER";
    case ast::DeclKind::New: return "NEW";
    case ast::DeclKind::Time: return "TIME";
    case ast::DeclKind::Tsamp: return "TSAMP";
  }
  return "?";
}

// Walks function calls of an expression.
void for_each_call(const ast::Expr& e, const std::function<void(const ast::Expr&, const ast::Call&)>& f) {
  std::visit(
      [&](const auto& n) {
        using T = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<T, ast::Unary>) {
          for_each_call(*n.operand, f);
        } else if constexpr (std::is_same_v<T, ast::Binary>) {
          for_each_call(*n.lhs, f);
          for_each_call(*n.rhs, f);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          f(e, n);
          for (const auto& a : n.args) for_each_call(*a, f);
        } else if constexpr (std::is_same_v<T, ast::Conditional>) {
          for_each_call(*n.condition, f);
          for_each_call(*n.then_value, f);
          for_each_call(*n.else_value, f);
        }
      },
      e.node);
}

class Checker {
 public:
  Checker(std::shared_ptr<const ast::SystemFile> file, const ast::System& sys, Diagnostics& diags)
      : diags_(diags), src_(file->source) {
    out_ = std::make_shared<CheckedSystem>();
    out_->file = std::move(file);
    out_->ast = &sys;
    out_->source = src_;
    out_->name = sys.name.text;
    out_->key = sys.name.key;
    out_->kind = sys.kind;
  }

  CheckedSystemPtr run() {
    const size_t errors_before = diags_.size();
    declarations();
    pair_states();
    values();
    assignments();
    completeness();
    references();
    whens();
    calls();
    if (diags_.size() != errors_before) return nullptr;
    return out_;
  }

 private:
  CheckedSystem& sys() { return *out_; }
  bool connecting() const { return out_->kind == ast::SystemKind::Connecting; }
  bool discrete() const { return out_->kind == ast::SystemKind::Discrete; }

  std::string line_of(uint32_t offset) const {
    return "line " + std::to_string(src_->locate(offset).line);
  }

  Diagnostic& error(uint32_t offset, std::string msg, uint32_t length = 1) {
    return diags_.error(src_, offset, std::move(msg), length);
  }

  int add_var(const ast::Name& n, VarKind kind) {
    Variable v;
    v.name = n.text;
    v.key = n.key;
    v.kind = kind;
    v.offset = n.offset;
    sys().vars.push_back(v);
    const int i = static_cast<int>(sys().vars.size()) - 1;
    sys().index[n.key] = i;
    return i;
  }

  bool reserved(const ast::Name& n) {
    if (builtin_constant(n.key)) {
      error(n.offset, "'" + n.text + "' is a built-in constant and cannot name a variable", n.length());
      return true;
    }
    return false;
  }

  void declarations() {
    for (const ast::Declaration& d : out_->ast->declarations) {
      if (connecting() && d.kind != ast::DeclKind::Time) {
        error(d.offset, std::string("a CONNECTING SYSTEM declares only TIME, not ") + decl_keyword(d.kind),
              static_cast<uint32_t>(std::string_view(decl_keyword(d.kind)).size()));
        continue;
      }
      if (d.kind == ast::DeclKind::Der && discrete()) {
        error(d.offset, "DER belongs to CONTINUOUS systems; a DISCRETE SYSTEM pairs STATE with NEW", 3);
        continue;
      }
      if ((d.kind == ast::DeclKind::New || d.kind == ast::DeclKind::Tsamp) && !discrete()) {
        error(d.offset, std::string(decl_keyword(d.kind)) + " belongs to DISCRETE systems",
              static_cast<uint32_t>(std::string_view(decl_keyword(d.kind)).size()));
        continue;
      }
      for (const ast::Name& n : d.names) declare(d, n);
    }
  }

  void declare(const ast::Declaration& d, const ast::Name& n) {
    if (reserved(n)) return;
    const int existing = sys().find(n.key);
    auto twice = [&](const char* as) {
      error(n.offset, "'" + n.text + "' is declared twice (as " + as + " here, first at " +
                          line_of(sys().vars[existing].offset) + ")",
            n.length());
    };
    switch (d.kind) {
      case ast::DeclKind::Output: {
        if (existing < 0) {
          sys().vars[add_var(n, VarKind::Auxiliary)].output = true;
        } else {
          Variable& v = sys().vars[existing];
          if (v.output) return twice("OUTPUT");
          if (v.kind == VarKind::Input) {
            error(n.offset, "'" + n.text + "' is an INPUT and cannot also be an OUTPUT", n.length());
            return;
          }
          if (v.kind == VarKind::Time) {
            error(n.offset, "the time variable '" + n.text + "' cannot be an OUTPUT", n.length());
            return;
          }
          v.output = true;
        }
        return;
      }
      case ast::DeclKind::Input:
      case ast::DeclKind::State:
      case ast::DeclKind::Time: {
        const VarKind k = d.kind == ast::DeclKind::Input ? VarKind::Input
                          : d.kind == ast::DeclKind::Time ? VarKind::Time
                          : discrete() ? VarKind::DiscreteState
                                       : VarKind::State;
        if (existing >= 0) {
          Variable& v = sys().vars[existing];
          // OUTPUT x may name a state declared later; anything else clashes.
          const bool output_only = v.output && v.kind == VarKind::Auxiliary;
          if (output_only && k != VarKind::Input && k != VarKind::Time) {
            v.kind = k;
          } else if (output_only) {
            error(n.offset, "'" + n.text + "' is an OUTPUT and cannot also be " +
                                (k == VarKind::Input ? "an INPUT" : "the time variable"),
                  n.length());
            return;
          } else {
            return twice(decl_keyword(d.kind));
          }
        } else {
          add_var(n, k);
        }
        const int i = sys().find(n.key);
        if (k == VarKind::State || k == VarKind::DiscreteState) sys().states.push_back(i);
        if (k == VarKind::Time) {
          if (sys().time_var >= 0 && sys().time_var != i) {
            error(n.offset, "a system has one TIME variable; '" + sys().vars[sys().time_var].name +
                                "' was declared at " + line_of(sys().vars[sys().time_var].offset),
                  n.length());
            return;
          }
          sys().time_var = i;
        }
        return;
      }
      case ast::DeclKind::Der:
      case ast::DeclKind::New:
      case ast::DeclKind::Tsamp: {
        int i = existing;
        if (i >= 0) {
          const Variable& v = sys().vars[i];
          const bool output_only = v.output && v.kind == VarKind::Auxiliary;
          if (!output_only) return twice(decl_keyword(d.kind));
        } else {
          i = add_var(n, VarKind::Auxiliary);
        }
        Variable& v = sys().vars[i];
        if (d.kind == ast::DeclKind::Der) {
          v.kind = VarKind::Derivative;
          ders_.push_back({i, n.offset});
        } else if (d.kind == ast::DeclKind::New) {
          v.kind = VarKind::NextValue;
          ders_.push_back({i, n.offset});
        } else {
          if (sys().tsamp_var >= 0) {
            error(n.offset, "a system has one TSAMP variable; '" + sys().vars[sys().tsamp_var].name +
                                "' was declared at " + line_of(sys().vars[sys().tsamp_var].offset),
                  n.length());
            return;
          }
          v.kind = VarKind::SampleTime;
          sys().tsamp_var = i;
        }
        return;
      }
    }
  }

  // DER (NEW) names pair with STATE names by position.
  void pair_states() {
    if (connecting()) return;
    const char* word = discrete() ? "NEW" : "DER";
    const size_t ns = sys().states.size(), nd = ders_.size();
    for (size_t i = 0; i < std::min(ns, nd); ++i) {
      Variable& s = sys().vars[sys().states[i]];
      Variable& d = sys().vars[ders_[i].first];
      s.paired = ders_[i].first;
      d.paired = sys().states[i];
    }
    if (ns > nd) {
      const Variable& s = sys().vars[sys().states[nd]];
      auto& e = error(s.offset,
                      std::to_string(ns) + " states but " + std::to_string(nd) + " " + word +
                          (nd == 1 ? " name" : " names") + ": state '" + s.name + "' has no " +
                          (discrete() ? "NEW value" : "derivative"),
                      static_cast<uint32_t>(s.name.size()));
      diags_.note(e, nullptr, 0,
                  std::string(word) + " names pair with STATE names by position");
    } else if (nd > ns) {
      const Variable& d = sys().vars[ders_[ns].first];
      auto& e = error(d.offset,
                      std::to_string(nd) + " " + word + " names but " + std::to_string(ns) +
                          (ns == 1 ? " state" : " states") + ": '" + d.name + "' has no state",
                      static_cast<uint32_t>(d.name.size()));
      diags_.note(e, nullptr, 0,
                  std::string(word) + " names pair with STATE names by position");
    }
  }

  void values() {
    for (const ast::ValueDef& def : out_->ast->values) {
      if (reserved(def.name)) continue;
      int i = sys().find(def.name.key);
      if (i >= 0) {
        Variable& v = sys().vars[i];
        if (v.value) {
          error(def.name.offset, "'" + def.name.text + "' is given a value twice (first at " +
                                     line_of(v.value_offset) + ")",
                def.name.length());
          continue;
        }
        if (v.kind == VarKind::Time) {
          error(def.name.offset, "the time variable '" + v.name + "' cannot be given a value",
                def.name.length());
          continue;
        }
        if (v.computed()) {
          const char* what = v.kind == VarKind::Derivative   ? "a derivative"
                             : v.kind == VarKind::NextValue  ? "a NEW value"
                             : v.kind == VarKind::SampleTime ? "the sample time"
                                                             : "an output";
          error(def.name.offset, "'" + v.name + "' is " + what +
                                     ", computed by the system; it cannot be given a value",
                def.name.length());
          continue;
        }
      } else {
        i = add_var(def.name, VarKind::Parameter);
      }
      Variable& v = sys().vars[i];
      v.value_offset = def.name.offset;
      auto value = evaluate_constant(
          def.value, src_,
          constants_only(src_, "; a value must be a constant expression (use INITIAL "
                               "statements for values derived from parameters)"),
          diags_);
      v.value = value ? *value : 0.0;
    }
  }

  void assignments() {
    bool seen_initial = false;
    for (const ast::SectionMark& m : out_->ast->sections) {
      if (m.starts == ast::Section::Initial) {
        if (seen_initial) error(m.offset, "a second INITIAL section", 7);
        seen_initial = true;
      } else if (!seen_initial) {
        error(m.offset, "SORT without INITIAL (SORT ends the INITIAL statements)", 4);
      }
    }
    for (const ast::Assignment& a : out_->ast->assignments) {
      const ast::Name& n = a.target.name;
      if (a.target.system) {
        if (!connecting()) {
          error(n.offset, "only a CONNECTING SYSTEM can assign '" + n.text + "[" +
                              a.target.system->text + "]'",
                n.length());
        } else if (a.section == ast::Section::Initial) {
          error(n.offset, "connections belong in the SORT section, not INITIAL", n.length());
        } else {
          sys().connections.push_back(&a);
        }
        continue;
      }
      if (reserved(n)) continue;
      int i = sys().find(n.key);
      if (i < 0) {
        i = add_var(n, VarKind::Auxiliary);
      } else {
        Variable& v = sys().vars[i];
        switch (v.kind) {
          case VarKind::Input:
            error(n.offset, "cannot assign the input '" + v.name +
                                "'; inputs are set by a CONNECTING SYSTEM",
                  n.length());
            continue;
          case VarKind::State:
            error(n.offset, "cannot assign the state '" + v.name + "'; assign its derivative" +
                                (v.paired >= 0 ? " '" + sys().vars[v.paired].name + "'" : std::string()) +
                                " instead",
                  n.length());
            continue;
          case VarKind::DiscreteState:
            error(n.offset, "cannot assign the state '" + v.name + "'; assign its NEW value" +
                                (v.paired >= 0 ? " '" + sys().vars[v.paired].name + "'" : std::string()) +
                                " instead",
                  n.length());
            continue;
          case VarKind::Time:
            error(n.offset, "cannot assign the time variable '" + v.name + "'", n.length());
            continue;
          case VarKind::Parameter:
            error(n.offset, "'" + v.name + "' is a parameter (given a value at " +
                                line_of(v.value_offset) + ") and cannot also be assigned",
                  n.length());
            continue;
          case VarKind::Derivative:
          case VarKind::NextValue:
          case VarKind::SampleTime:
          case VarKind::Auxiliary:
            if (v.definition) {
              error(n.offset, "'" + v.name + "' is assigned twice (first at " +
                                  line_of(v.definition->offset) + ")",
                    n.length());
              continue;
            }
            break;
        }
      }
      sys().vars[i].definition = &a;
      (a.section == ast::Section::Initial ? sys().initial : sys().dynamic).push_back(&a);
    }
  }

  void completeness() {
    if (discrete() && sys().tsamp_var < 0) {
      auto& e = error(out_->ast->name.offset,
                      "DISCRETE SYSTEM " + sys().name + " has no TSAMP variable",
                      out_->ast->name.length());
      diags_.note(e, nullptr, 0,
                  "declare 'TSAMP ts' and assign the next sampling time, e.g. 'ts = t + h'");
    }
    for (const Variable& v : sys().vars) {
      if (!v.computed() || v.definition) continue;
      const uint32_t len = static_cast<uint32_t>(v.name.size());
      if (v.kind == VarKind::Derivative) {
        error(v.offset, "the derivative '" + v.name + "'" +
                            (v.paired >= 0 ? " of state '" + sys().vars[v.paired].name + "'" : std::string()) +
                            " is never assigned",
              len);
      } else if (v.kind == VarKind::NextValue) {
        error(v.offset, "the NEW value '" + v.name + "'" +
                            (v.paired >= 0 ? " of state '" + sys().vars[v.paired].name + "'" : std::string()) +
                            " is never assigned",
              len);
      } else if (v.kind == VarKind::SampleTime) {
        error(v.offset, "the sample time '" + v.name + "' is never assigned (e.g. '" + v.name +
                            " = t + h')",
              len);
      } else if (v.output) {
        error(v.offset, "the output '" + v.name + "' is never assigned", len);
      }
    }
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Variable& v : out_->vars) out.push_back(v.name);
    return out;
  }

  void check_ref(const ast::Ref& r, ast::Section section) {
    if (r.system) {
      if (!connecting())
        error(r.name.offset, "only a CONNECTING SYSTEM can name another system's variable '" +
                                 r.name.text + "[" + r.system->text + "]'",
              r.name.length());
      return;  // resolved when the systems are assembled
    }
    const int i = sys().find(r.name.key);
    if (i < 0) {
      if (builtin_constant(r.name.key)) return;
      {
        auto& e = error(r.name.offset, "undefined name '" + r.name.text + "'" +
                                           did_you_mean(r.name.text, names()),
                        r.name.length());
        if (connecting())
          diags_.note(e, nullptr, 0,
                      "name another system's variable as '" + r.name.text +
                          "[system]', or give '" + r.name.text + "' a value with '" +
                          r.name.text + ": 0'");
        else
          diags_.note(e, nullptr, 0,
                      "give it a value with '" + r.name.text + ": 0' or declare it with 'INPUT " +
                          r.name.text + "'");
      }
      return;
    }
    if (section == ast::Section::Initial) {
      const Variable& v = sys().vars[i];
      const bool ok = v.kind == VarKind::Parameter || v.is_state() || v.kind == VarKind::Time ||
                      (v.computed() && v.definition &&
                       v.definition->section == ast::Section::Initial);
      if (!ok)
        error(r.name.offset, "INITIAL statements run once before the simulation and cannot use '" +
                                 v.name + "', " + (v.kind == VarKind::Input ? "an " : "a ") +
                                 std::string(kind_name(v.kind)) +
                                 " that changes during it",
              r.name.length());
    }
  }

  void references() {
    for (const ast::Assignment& a : out_->ast->assignments)
      for_each_ref(a.value, [&](const ast::Ref& r) { check_ref(r, a.section); });
  }

  // A WHEN's condition is a relation whose crossing the solver can locate
  // (or relations joined by AND, OR, NOT); `==` and `<>` hold only at an
  // instant and never become true in a way root finding sees. The first
  // part that is not such a relation, or null.
  static const ast::Expr* not_locatable(const ast::Expr& e) {
    if (const auto* u = std::get_if<ast::Unary>(&e.node))
      return u->op == ast::UnaryOp::Not ? not_locatable(*u->operand) : &e;
    const auto* b = std::get_if<ast::Binary>(&e.node);
    if (!b) return &e;
    switch (b->op) {
      case ast::BinaryOp::And:
      case ast::BinaryOp::Or:
        if (const ast::Expr* bad = not_locatable(*b->lhs)) return bad;
        return not_locatable(*b->rhs);
      case ast::BinaryOp::Lt:
      case ast::BinaryOp::Le:
      case ast::BinaryOp::Gt:
      case ast::BinaryOp::Ge: return nullptr;
      default: return &e;
    }
  }

  void whens() {
    for (const ast::When& w : out_->ast->whens) {
      if (out_->kind != ast::SystemKind::Continuous) {
        error(w.offset, "WHEN belongs to CONTINUOUS systems: it resets continuous states", 4);
        continue;
      }
      if (w.section == ast::Section::Initial) {
        error(w.offset, "WHEN cannot stand among the INITIAL statements (they run once, before the "
                        "simulation); put it after SORT",
              4);
        continue;
      }
      const size_t errors_before = diags_.size();
      for_each_ref(w.condition, [&](const ast::Ref& r) { check_ref(r, ast::Section::Dynamic); });
      if (const ast::Expr* bad = not_locatable(w.condition)) {
        const auto* b = std::get_if<ast::Binary>(&bad->node);
        const bool equality =
            b && (b->op == ast::BinaryOp::Eq || b->op == ast::BinaryOp::Ne);
        auto& e = error(bad->offset,
                        equality ? std::string("a WHEN condition cannot use '==' or '<>': an "
                                               "equality holds only at an instant the solver "
                                               "cannot stop on")
                                 : std::string("a WHEN condition is a relation (<, <=, >, >=) "
                                               "or relations joined by AND, OR and NOT"),
                        bad->end - bad->offset);
        diags_.note(e, nullptr, 0,
                    equality ? "write the crossing as a relation: 'WHEN x >= 1 THEN ...' fires "
                               "when x reaches 1"
                             : "e.g. 'WHEN h < 0 AND v < 0 THEN v = -e*v'");
      }
      std::vector<int> reset;
      for (const ast::Reset& r : w.resets) {
        for_each_ref(r.value, [&](const ast::Ref& ref) { check_ref(ref, ast::Section::Dynamic); });
        const ast::Name& n = r.target.name;
        if (r.target.system) {
          error(n.offset, "a WHEN resets states of its own system, not '" + n.text + "[" +
                              r.target.system->text + "]'",
                n.length());
          continue;
        }
        const int i = sys().find(n.key);
        if (i < 0) {
          std::vector<std::string> states;
          for (int st : sys().states) states.push_back(sys().vars[st].name);
          error(n.offset, "undefined name '" + n.text + "'" + did_you_mean(n.text, states) +
                              "; a WHEN resets the states of its system",
                n.length());
          continue;
        }
        const Variable& v = sys().vars[i];
        if (v.kind != VarKind::State) {
          std::string states;
          for (int st : sys().states) states += (states.empty() ? "" : " ") + sys().vars[st].name;
          const std::string what =
              v.kind == VarKind::Derivative && v.paired >= 0
                  ? "the derivative of '" + sys().vars[v.paired].name + "'"
              : v.kind == VarKind::Input ? std::string("an input")
              : v.kind == VarKind::Time  ? std::string("the time variable")
                                         : "a " + std::string(kind_name(v.kind));
          auto& e = error(n.offset, "'" + v.name + "' is " + what +
                                        ", not a state; a WHEN resets states only",
                          n.length());
          diags_.note(e, nullptr, 0,
                      states.empty() ? "this system has no states (declare them with STATE)"
                                     : "the states of " + sys().name + ": " + states);
          continue;
        }
        if (std::find(reset.begin(), reset.end(), i) != reset.end()) {
          error(n.offset, "'" + v.name + "' is reset twice by this WHEN", n.length());
          continue;
        }
        reset.push_back(i);
      }
      if (diags_.size() == errors_before) sys().whens.push_back(&w);
    }
  }

  void calls() {
    std::vector<const ast::Expr*> exprs;
    for (const ast::Assignment& a : out_->ast->assignments) exprs.push_back(&a.value);
    for (const ast::When& w : out_->ast->whens) {
      exprs.push_back(&w.condition);
      for (const ast::Reset& r : w.resets) exprs.push_back(&r.value);
    }
    for (const ast::Expr* x : exprs)
      for_each_call(*x, [&](const ast::Expr& e, const ast::Call& c) {
        const Builtin* f = find_builtin(c.function.key);
        if (!f) {
          std::vector<std::string> known;
          for (const Builtin& b : builtins()) known.emplace_back(b.name);
          error(c.function.offset, "unknown function '" + c.function.text + "'" +
                                       did_you_mean(c.function.text, known),
                c.function.length());
          return;
        }
        const int n = static_cast<int>(c.args.size());
        if (n < f->min_args || (f->max_args >= 0 && n > f->max_args)) {
          std::string want = f->max_args < 0 ? "at least " + std::to_string(f->min_args)
                             : f->min_args == f->max_args
                                 ? std::to_string(f->min_args)
                                 : std::to_string(f->min_args) + " to " + std::to_string(f->max_args);
          error(c.function.offset, "'" + c.function.text + "' takes " + want + " argument" +
                                       (want == "1" ? "" : "s") + ", not " + std::to_string(n),
                static_cast<uint32_t>(e.end - e.offset));
        }
      });
  }

  Diagnostics& diags_;
  SourcePtr src_;
  std::shared_ptr<CheckedSystem> out_;
  std::vector<std::pair<int, uint32_t>> ders_;  // DER/NEW variables in order
};

}  // namespace

CheckedSystemPtr block_system(std::shared_ptr<Block> block, std::string name,
                              std::string type_name) {
  auto cs = std::make_shared<CheckedSystem>();
  cs->source = std::make_shared<const Source>("<block " + type_name + ">", "");
  cs->name = name;
  cs->key = ast::lower(name);
  cs->kind = ast::SystemKind::Continuous;
  for (const BlockVariable& bv : block->variables()) {
    Variable v;
    v.name = bv.name;
    v.key = ast::lower(bv.name);
    v.paired = bv.paired;
    // A block's Output is an auxiliary that is an output; its states say
    // themselves whether they are outputs too.
    v.output = bv.output || bv.kind == BlockVarKind::Output;
    switch (bv.kind) {
      case BlockVarKind::Input: v.kind = VarKind::Input; break;
      case BlockVarKind::Output: v.kind = VarKind::Auxiliary; break;
      case BlockVarKind::State: v.kind = VarKind::State; break;
      case BlockVarKind::Derivative: v.kind = VarKind::Derivative; break;
      case BlockVarKind::Parameter: v.kind = VarKind::Parameter; break;
      case BlockVarKind::Auxiliary: v.kind = VarKind::Auxiliary; break;
      case BlockVarKind::Time: v.kind = VarKind::Time; break;
      // Held between events; no NEW value pairs it (the block changes it itself).
      case BlockVarKind::Discrete: v.kind = VarKind::DiscreteState; break;
      case BlockVarKind::Switch: v.kind = VarKind::Auxiliary; break;
    }
    if (bv.has_value || bv.kind == BlockVarKind::Parameter || bv.kind == BlockVarKind::State ||
        bv.kind == BlockVarKind::Discrete)
      v.value = bv.value;
    cs->index[v.key] = static_cast<int>(cs->vars.size());
    if (v.kind == VarKind::State) cs->states.push_back(static_cast<int>(cs->vars.size()));
    if (v.kind == VarKind::Time) cs->time_var = static_cast<int>(cs->vars.size());
    cs->vars.push_back(std::move(v));
  }
  cs->block = std::move(block);
  return cs;
}

std::vector<CheckedSystemPtr> check_systems(std::shared_ptr<const ast::SystemFile> file,
                                            Diagnostics& diags) {
  std::vector<CheckedSystemPtr> out;
  for (const ast::System& s : file->systems) {
    Checker c(file, s, diags);
    if (auto checked = c.run()) out.push_back(std::move(checked));
  }
  return out;
}

}  // namespace clyde::interp
