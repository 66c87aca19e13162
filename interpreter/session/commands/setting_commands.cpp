// Settings: PAR and INIT (parameters and initial values), STORE, ALGOR and
// ERROR (the solver).
#include <cmath>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/argument_forms.hpp"

namespace clyde::interp {

// A parameter's or a state's setting (what the next run starts from).
void CommandRunner::show_value(int v) {
  s_.out() << model().display_name(v) << ": " << format_number(s_.setting(v)) << '\n';
}

void CommandRunner::set_values(bool parameters) {
  const Model& m = model();
  if (cmd_.args.empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v) {
      const ModelVariable& mv = m.variables()[v];
      const bool wanted = parameters ? mv.settable_by_par()
                                     : mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState;
      if (wanted) show_value(static_cast<int>(v));
    }
    return;
  }
  // Check every argument before changing anything.
  std::vector<std::pair<int, double>> changes;
  std::vector<int> shows;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const ast::CommandArg& a = cmd_.args[i];
    const int v = a.kind == ast::CommandArg::Kind::Assignment ? variable(*a.target, a.offset)
                                                               : variable(i);
    const ModelVariable& mv = m.variables()[v];
    const std::string name = m.display_name(v);
    const uint32_t len = std::max<uint32_t>(1, (a.target ? a.target->name.length() : a.end - a.offset));
    if (parameters && !mv.settable_by_par()) {
      std::string why;
      if (mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState)
        why = "'" + name + "' is a state; set its initial value with 'init " + name + ": ...'";
      else if (mv.kind == VarKind::Input)
        why = "'" + name + "' is an input connected by a connecting system";
      else if (mv.kind == VarKind::Time)
        why = "'" + name + "' is the time variable";
      else
        why = "'" + name + "' is computed by the system and cannot be set";
      fail(a.offset, why, len);
    }
    if (!parameters && mv.kind != VarKind::State && mv.kind != VarKind::DiscreteState) {
      fail(a.offset, "'" + name + "' is " +
                         (mv.settable_by_par() ? std::string("a parameter; set it with 'par ") + name + ": ...'"
                                       : std::string("not a state; init sets initial values of states")),
           len);
    }
    if (a.kind != ast::CommandArg::Kind::Assignment) {
      shows.push_back(v);
      continue;
    }
    const double value = value_of(*a.value);
    if (!std::isfinite(value))
      fail(a.value->offset, "the value of '" + name + "' must be finite, not " + format_number(value),
           a.value->end - a.value->offset);
    if (parameters)
      if (auto why = s_.parameter_problem(v, value)) fail(a.value->offset, *why, a.value->end - a.value->offset);
    changes.emplace_back(v, value);
  }
  for (auto [v, value] : changes) {
    if (parameters)
      s_.set_parameter(v, value);
    else
      s_.set_initial_value(v, value);
  }
  for (int v : shows) show_value(v);
}

void CommandRunner::par() { set_values(true); }
void CommandRunner::init() { set_values(false); }

std::vector<int> CommandRunner::store_list() {
  const Model& m = model();
  std::vector<int> out;
  if (s_.store_names().empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v) {
      const VarKind k = m.variables()[v].kind;
      if (k != VarKind::Parameter && k != VarKind::Time && !m.variables()[v].settable_by_par())
        out.push_back(static_cast<int>(v));
    }
    return out;
  }
  for (const std::string& name : s_.store_names()) {
    // Checked by `store` when typed; parsed again for the model of now.
    auto text = std::make_shared<const Source>("<store list>", name);
    Diagnostics diags;
    const std::optional<ast::Ref> ref = parse_reference(text, 0, static_cast<uint32_t>(name.size()), diags);
    if (!ref) fail(cmd_.offset, "the store list's '" + name + "' is not a variable name", cmd_.verb.length());
    if (!ref->system && s_.names_time(ref->name.key)) continue;  // the time
    const int v = variable(ref->name.text, ref->system ? ref->system->text : std::string(), cmd_.offset,
                           cmd_.verb.length());
    if (m.variables()[v].kind == VarKind::Time) continue;  // time is always stored
    out.push_back(v);
  }
  return out;
}

void CommandRunner::store() {
  if (cmd_.args.empty()) {
    if (s_.store_names().empty()) {
      s_.out() << "store: every variable (no store list given)\n";
    } else {
      s_.out() << "store " << join(s_.store_names(), " ") << '\n';
    }
    return;
  }
  std::vector<std::string> names;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    // Time is always stored; other names are checked now when they can be.
    if (s_.model() ? variable_or_time(i) == kTime : s_.names_time(ast::lower(word(i)))) continue;
    names.push_back(word(i));
  }
  s_.set_store_names(names);
}

void CommandRunner::algor() {
  if (cmd_.args.empty()) {
    s_.out() << "algor " << method_name(s_.settings().method);
    if (s_.settings().step > 0) s_.out() << ' ' << format_number(s_.settings().step);
    s_.out() << (is_fixed_step(s_.settings().method)
                     ? (s_.settings().step > 0 ? "  (fixed step)" : "  (fixed step: the store interval)")
                     : (s_.settings().step > 0 ? "  (variable step, largest step)" : "  (variable step)"))
             << '\n';
    return;
  }
  need_args(1, 2);
  const std::string name = word(0);
  auto m = method_from_name(ast::lower(name));
  if (!m) {
    std::vector<std::string> names;
    for (auto n : method_names()) names.emplace_back(n);
    fail_arg(0, "unknown method '" + name + "'" + did_you_mean(name, names) + "; methods: " +
                    join(names, " "));
  }
  double h = 0;
  if (cmd_.args.size() > 1) {
    h = number(1);
    if (!(h > 0) || !std::isfinite(h)) fail_arg(1, "the step must be positive");
  }
  SolverSettings st = s_.settings();
  st.method = *m;
  st.step = h;
  s_.set_settings(st);
}

void CommandRunner::error() {
  if (cmd_.args.empty()) {
    s_.out() << "error " << format_number(s_.settings().rtol) << ' '
             << format_number(s_.settings().atol) << "  (relative, absolute)\n";
    return;
  }
  need_args(1, 2);
  const double rel = number(0);
  const double abs = cmd_.args.size() > 1 ? number(1) : rel;
  // Below a few units of double precision no solver can meet a relative
  // tolerance (SUNDIALS refuses it only when the run starts).
  constexpr double kFinestRelative = 1e-15;
  if (!(rel > 0) || !std::isfinite(rel))
    fail_arg(0, "the tolerance must be positive, not " + format_number(rel));
  if (rel < kFinestRelative)
    fail_arg(0, "a relative tolerance below " + format_number(kFinestRelative) +
                    " cannot be met in double precision (given " + format_number(rel) + ")");
  if (!(abs > 0) || !std::isfinite(abs))
    fail_arg(cmd_.args.size() > 1 ? 1 : 0, "the tolerance must be positive, not " + format_number(abs));
  SolverSettings st = s_.settings();
  st.rtol = rel;
  st.atol = abs;
  s_.set_settings(st);
}


}  // namespace clyde::interp
