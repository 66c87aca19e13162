#include "interpreter/session/commands.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "interpreter/ops/const_eval.hpp"
#include "interpreter/analysis/frequency.hpp"
#include "interpreter/session/help_text.hpp"
#include "interpreter/session/progress_bar.hpp"
#include "interpreter/system/block_doc.hpp"
#include "interpreter/text/suggest.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

namespace {

std::string significant(double x, int digits = 10) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

}  // namespace

const std::vector<CommandInfo>& command_table() {
  static const std::vector<CommandInfo> table = {
      {"syst", "syst FILE ...", "load the systems of the named files together (replacing those loaded)",
       &CommandRunner::syst},
      {"par", "par [NAME[: VALUE] ...]", "set or show parameters", &CommandRunner::par},
      {"init", "init [NAME[: VALUE] ...]", "set or show initial values of states",
       &CommandRunner::init},
      {"store", "store [VAR ...]", "choose the variables recorded during simu", &CommandRunner::store},
      {"simu", "simu [T0 T1 [DT] | cont T2 [DT]]",
       "simulate from T0 to T1 storing every DT; alone, repeat; cont, go on from the last state",
       &CommandRunner::simu},
      {"algor", "algor [METHOD [H]]",
       "choose the integration method: dopri45 rkf45 adams bdf (variable step, H = largest step) "
       "or rk4 euler (fixed step H)",
       &CommandRunner::algor},
      {"error", "error [REL [ABS]]", "set or show the error tolerances of variable-step methods",
       &CommandRunner::error},
      {"disp", "disp [VAR ... | solver | events | runs]",
       "show current values, the last run's solver statistics or events, or the kept runs",
       &CommandRunner::disp},
      {"plot", "plot VAR ... | plot Y(X)", "plot stored variables of the last run against time (or Y against X) in the current panel",
       &CommandRunner::plot},
      {"show", "show VAR ...", "add stored variables of the last run to the current panel, keeping its axes",
       &CommandRunner::show},
      {"ashow", "ashow VAR ...", "add stored variables to the current panel, scaling its axes anew",
       &CommandRunner::ashow},
      {"axes", "axes [h X0 X1] [v Y0 Y1]", "fix the current panel's axes (alone: automatic again)",
       &CommandRunner::axes},
      {"split", "split ROWS COLS [PANEL]", "lay out panels on a grid and select one (row by row)",
       &CommandRunner::split},
      {"text", "text ['TITLE']", "title the current panel", &CommandRunner::text},
      {"hcopy", "hcopy FILE", "write the plot to FILE (.svg, .png or .pdf)", &CommandRunner::hcopy},
      {"export", "export FILE [VAR ...]",
       "write the last run's stored variables to FILE (.csv, or SIMNON's .d layout)",
       &CommandRunner::export_results},
      {"freq", "freq VAR [T0 [T1]]",
       "the dominant oscillation frequency of a stored variable (from T0 to T1), by mean "
       "crossings and by spectral peak",
       &CommandRunner::freq},
      {"list", "list [sorted | FILE]", "show the sorted statements of the model, or a system file",
       &CommandRunner::list},
      {"save", "save FILE", "write the parameters and initial values to FILE (.par added) as PAR and INIT commands",
       &CommandRunner::save},
      {"get", "get FILE", "read parameters and initial values written by save", &CommandRunner::get},
      {"import", "import FILE.csv", "add measured data as a system whose outputs are its columns, interpolated in time",
       &CommandRunner::import},
      {"let", "let NAME = EXPRESSION", "set a macro variable (used in numbers as NAME, in words as $NAME)",
       &CommandRunner::let},
      {"write", "write ITEM ...", "print text, numbers and the values of variables",
       &CommandRunner::write},
      {"for", "for NAME = FIRST to LAST [step STEP] ... next [NAME]",
       "repeat the commands up to NEXT (in macros and command files)", nullptr},
      {"next", "next [NAME]", "end a FOR loop", nullptr},
      {"if", "if CONDITION goto LABEL", "jump when the condition holds (non-zero)", nullptr},
      {"goto", "goto LABEL", "jump to LABEL (in macros and command files)", nullptr},
      {"label", "label NAME", "a place GOTO can jump to", nullptr},
      {"help", "help [COMMAND]", "describe the commands", &CommandRunner::help},
      {"stop", "stop", "leave Clyde", &CommandRunner::stop},
  };
  return table;
}

const CommandInfo* find_command(std::string_view lower_name) {
  for (const CommandInfo& c : command_table())
    if (c.name == lower_name) return &c;
  return nullptr;
}

// ---- search path ---------------------------------------------------------

std::optional<fs::path> find_on_path(const std::string& name, const std::vector<fs::path>& dirs) {
  std::error_code ec;
  const std::vector<std::string> names = {name, name + ".t"};
  if (name.find('/') != std::string::npos) {
    for (const std::string& n : names)
      if (fs::is_regular_file(n, ec)) return fs::path(n);
    return std::nullopt;
  }
  for (const fs::path& dir : dirs) {
    // Files of the current directory are named without "./".
    auto in_dir = [&](const fs::path& file) { return dir == "." ? file.filename() : file; };
    for (const std::string& n : names)
      if (fs::is_regular_file(dir / n, ec)) return in_dir(dir / n);
    // Names are case-insensitive: ThreeLinkSys.t answers to threelinksys.
    fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      for (const std::string& n : names)
        if (ast::lower(file) == ast::lower(n) && it->is_regular_file(ec)) return in_dir(it->path());
    }
  }
  return std::nullopt;
}

// ---- argument access -----------------------------------------------------

void CommandRunner::fail(uint32_t offset, const std::string& message, uint32_t length) {
  UserError e;
  e.diagnostics.error(src_, offset, message, length);
  throw e;
}

void CommandRunner::fail_arg(size_t i, const std::string& message) {
  const ast::CommandArg& a = cmd_.args[i];
  fail(a.offset, message, std::max<uint32_t>(1, a.end - a.offset));
}

void CommandRunner::need_args(size_t min, size_t max) {
  const CommandInfo* info = find_command(cmd_.verb.key);
  const std::string usage = info ? " (usage: " + std::string(info->usage) + ")" : "";
  if (cmd_.args.size() < min) fail(cmd_.end, "missing argument" + usage);
  if (cmd_.args.size() > max) fail_arg(max, "unexpected argument" + usage);
}

const Model& CommandRunner::model() {
  if (!s_.model_) fail(cmd_.offset, "no systems are loaded; load them first with 'syst FILE ...'",
                       cmd_.verb.length());
  return *s_.model_;
}

std::string CommandRunner::word(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  if (a.kind == ast::CommandArg::Kind::Assignment)
    fail_arg(i, "unexpected assignment here");
  if (a.kind == ast::CommandArg::Kind::Quoted) return expand(i, a.text);
  if (!s_.frames_.empty()) {
    const auto& args = s_.frames_.back().arguments;
    if (auto it = args.find(ast::lower(a.text)); it != args.end()) return it->second;
  }
  return expand(i, a.text);
}

// $name and ${name} in a word or a quoted string stand for a macro
// argument's text or a variable's value (`export out/run$i.csv`); $$ is a
// dollar sign.
std::string CommandRunner::expand(size_t i, const std::string& text) {
  std::string out;
  for (size_t k = 0; k < text.size();) {
    if (text[k] != '$') {
      out += text[k++];
      continue;
    }
    if (k + 1 < text.size() && text[k + 1] == '$') {  // $$ is a dollar sign
      out += '$';
      k += 2;
      continue;
    }
    size_t b = k + 1, e;
    const bool braced = b < text.size() && text[b] == '{';
    if (braced) {
      e = text.find('}', b);
      if (e == std::string::npos) fail_arg(i, "'${' without '}' in '" + text + "'");
      ++b;
    } else {
      e = b;
      while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '_')) ++e;
    }
    const std::string name = text.substr(b, e - b);
    if (name.empty()) fail_arg(i, "expected a name after '$' in '" + text + "'");
    const std::string key = ast::lower(name);
    std::optional<std::string> value;
    if (!s_.frames_.empty())
      if (auto it = s_.frames_.back().arguments.find(key); it != s_.frames_.back().arguments.end())
        value = it->second;
    if (!value)
      if (auto it = s_.variables_.find(key); it != s_.variables_.end()) value = format_number(it->second);
    if (!value) fail_arg(i, "'$" + name + "' names no macro argument or variable");
    out += *value;
    k = braced ? e + 1 : e;
  }
  return out;
}

double CommandRunner::value_of(const ast::Expr& e) {
  Diagnostics diags;
  NameLookup lookup = [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, src_, d); };
  auto v = evaluate_constant(e, src_, lookup, diags);
  if (!v) throw UserError{diags};
  return *v;
}

double CommandRunner::number(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  if (a.kind != ast::CommandArg::Kind::Word) fail_arg(i, "expected a number");
  Diagnostics diags;
  auto expr = parse_expression(src_, a.offset, a.end, diags);
  if (!expr) throw UserError{diags};
  return value_of(*expr);
}

int CommandRunner::variable(std::string_view name, std::string_view system, uint32_t offset,
                            uint32_t length) {
  const Model& m = model();
  const std::string key = ast::lower(name);
  if (!system.empty()) {
    const int s = m.find_system(ast::lower(system));
    if (s < 0) {
      std::vector<std::string> names;
      for (const auto& sys : m.systems()) names.push_back(sys->name);
      fail(offset, "no system named '" + std::string(system) + "'" +
                       did_you_mean(system, names) + "; loaded: " + join(names),
           length);
    }
    const int v = m.find_variable(key, s);
    if (v < 0) {
      std::vector<std::string> names;
      for (const Variable& var : m.systems()[s]->vars) names.push_back(var.name);
      fail(offset, m.systems()[s]->name + " has no variable '" + std::string(name) + "'" +
                       did_you_mean(name, names),
           length);
    }
    return v;
  }
  const std::vector<int> found = m.resolve_name(key);
  if (found.empty()) {
    std::vector<std::string> names;
    for (const ModelVariable& v : m.variables()) names.push_back(v.name);
    fail(offset, "no variable named '" + std::string(name) + "'" + did_you_mean(name, names),
         length);
  }
  if (found.size() > 1) {
    std::vector<std::string> q;
    for (int v : found) q.push_back(m.qualified_name(v));
    fail(offset, "'" + std::string(name) + "' is a variable of several systems: " + join(q) +
                     "; name one of them",
         length);
  }
  return found[0];
}

int CommandRunner::variable(const ast::Ref& ref, uint32_t) {
  const uint32_t len = ref.system ? ref.system->offset + ref.system->length() + 1 - ref.name.offset
                                  : ref.name.length();
  return variable(ref.name.text, ref.system ? ref.system->text : std::string(), ref.name.offset, len);
}

int CommandRunner::variable(size_t i) {
  const ast::CommandArg& a = cmd_.args[i];
  const std::string w = word(i);
  std::string name = w, system;
  const auto open = w.find('[');
  if (open != std::string::npos && w.back() == ']') {
    name = w.substr(0, open);
    system = w.substr(open + 1, w.size() - open - 2);
  }
  if (!ast::is_identifier(name) || (open != std::string::npos && !ast::is_identifier(system)))
    fail_arg(i, "expected a variable name (x or x[system]), not '" + w + "'");
  return variable(name, system, a.offset, std::max<uint32_t>(1, a.end - a.offset));
}

// ---- commands ------------------------------------------------------------

void CommandRunner::execute() {
  const CommandInfo* info = find_command(cmd_.verb.key);
  if (!info->handler)
    fail(cmd_.offset, "'" + cmd_.verb.text + "' works in macros and command files", cmd_.verb.length());
  (this->*(info->handler))();
}

fs::path CommandRunner::find_system_file(const std::string& name, uint32_t offset) {
  const std::vector<fs::path> dirs = s_.search_path();
  if (auto found = find_on_path(name, dirs)) return *found;
  std::vector<std::string> shown;
  for (const auto& d : dirs) shown.push_back(d.string());
  fail(offset, "cannot find a system file '" + name + "' (looked for " + name + " and " + name +
                   ".t in " + join(shown) + ")",
       static_cast<uint32_t>(name.size()));
}

// `[NAME=]BLOCK[(ARG,...)]`: a native block, named NAME (default: BLOCK),
// made from its arguments; an argument naming a file on the search path is
// passed as that file's path.
CheckedSystemPtr CommandRunner::block(size_t i, const std::string& spec) {
  std::string name, rest = spec;
  if (auto eq = spec.find('='); eq != std::string::npos) {
    name = spec.substr(0, eq);
    rest = spec.substr(eq + 1);
  }
  std::string type_text = rest;
  std::vector<std::string> args;
  if (auto open = rest.find('('); open != std::string::npos) {
    if (rest.back() != ')') fail_arg(i, "expected ')' to close the block's arguments in '" + spec + "'");
    type_text = rest.substr(0, open);
    std::stringstream ss(rest.substr(open + 1, rest.size() - open - 2));
    for (std::string a; std::getline(ss, a, ',');)
      if (!a.empty()) args.push_back(a);
  }
  const std::string type = ast::lower(type_text);
  const BlockType* bt = find_block_type(type);
  if (!bt) {
    std::vector<std::string> names = block_type_names();
    fail_arg(i, "no block named '" + type_text + "'" + did_you_mean(type, names) + "; blocks: " +
                    join(names, " "));
  }
  if (name.empty()) name = type_text;
  for (std::string& a : args)
    if (auto found = find_on_path(a, s_.search_path()); found && a.find('.') != std::string::npos)
      a = found->string();
  std::string error;
  std::unique_ptr<Block> made = bt->make(args, error);
  if (!made) fail_arg(i, "the block " + bt->name + " cannot be made: " + error);
  return block_system(std::move(made), name, bt->name);
}

// `[NAME=]FILE.csv`: measured data as a system named NAME (default: the
// file's stem).
CheckedSystemPtr CommandRunner::imported(size_t i, const std::string& spec) {
  std::string name, file = spec;
  if (auto eq = spec.find('='); eq != std::string::npos) {
    name = spec.substr(0, eq);
    file = spec.substr(eq + 1);
  }
  const fs::path path = find_system_file(file, cmd_.args[i].offset);
  if (name.empty()) name = path.stem().string();
  // The interpreter finds blocks only through the registry: `import` is one.
  const BlockType* importer = find_block_type("import");
  if (!importer) fail_arg(i, "importing data needs the native blocks, which this program was built without");
  std::string error;
  std::unique_ptr<Block> b = importer->make({path.string()}, error);
  if (!b) fail_arg(i, "cannot import '" + path.string() + "':\n" + error);
  return block_system(std::move(b), name, "import " + path.filename().string());
}

bool CommandRunner::is_csv(const std::string& spec) {
  const std::string l = ast::lower(spec);
  return l.size() > 4 && l.compare(l.size() - 4, 4, ".csv") == 0;
}

// Makes `systems` the loaded model; parameter and initial-value settings of
// variables that are still there (by system and name) are kept when `keep`.
void CommandRunner::load(std::vector<CheckedSystemPtr> systems, bool keep) {
  Diagnostics diags;
  ModelPtr model = Model::assemble(systems, diags);
  diags.sort_by_place();
  if (!model) throw UserError{diags};
  Overrides params, inits;
  if (keep && s_.model_) {
    for (auto [from, to] : {std::pair{&s_.parameters_, &params}, std::pair{&s_.initial_values_, &inits}})
      for (const auto& [var, value] : *from) {
        const ModelVariable& old = s_.model_->variables()[var];
        const int sys = model->find_system(s_.model_->systems()[old.system]->key);
        const int v = model->find_variable(old.key, sys);
        if (v >= 0) (*to)[v] = value;
      }
  }
  s_.systems_ = std::move(systems);
  s_.model_ = std::move(model);
  s_.parameters_ = std::move(params);
  s_.initial_values_ = std::move(inits);
  s_.run_state_ = RunState{};
  s_.last_run_.reset();
}

void CommandRunner::import() {
  need_args(1, 1);
  const std::string spec = word(0);
  if (!is_csv(spec)) fail_arg(0, "import reads a .csv file (a header row of names, time first)");
  std::vector<CheckedSystemPtr> systems = s_.systems_;
  systems.push_back(imported(0, spec));
  load(std::move(systems), true);
}

void CommandRunner::syst() {
  need_args(1, 1000);
  Diagnostics diags;
  std::vector<CheckedSystemPtr> systems;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const std::string name = word(i);
    if (is_csv(name)) {
      systems.push_back(imported(i, name));
      continue;
    }
    const bool block_spec = name.find('=') != std::string::npos || name.find('(') != std::string::npos;
    const bool on_path = find_on_path(name, s_.search_path()).has_value();
    if (block_spec || (!on_path && find_block_type(ast::lower(name)))) {
      systems.push_back(block(i, name));
      continue;
    }
    if (!on_path)
      if (auto near = nearest_name(name, block_type_names()))
        fail_arg(i, "no system file '" + name + "' on the search path, and no block of that name "
                    "(did you mean the block '" + *near + "'?)");
    const fs::path path = find_system_file(name, cmd_.args[i].offset);
    std::string why;
    SourcePtr src = read_source_file(path.string(), why);
    if (!src) fail_arg(i, why);
    if (!looks_like_system_file(*src))
      fail_arg(i, "'" + path.string() + "' holds no system (a system file starts with "
                                        "CONTINUOUS, DISCRETE or CONNECTING SYSTEM)");
    auto file = std::make_shared<ast::SystemFile>(parse_system_file(src, diags));
    for (auto& sys : check_systems(file, diags)) systems.push_back(sys);
  }
  diags.sort_by_place();
  if (diags.has_errors()) throw UserError{diags};
  load(std::move(systems), false);
}

void CommandRunner::show_value(int v) {
  const Model& m = model();
  const ModelVariable& mv = m.variables()[v];
  double value = mv.default_value;
  auto& overrides = mv.parameter ? s_.parameters_ : s_.initial_values_;
  if (auto it = overrides.find(v); it != overrides.end()) value = it->second;
  if (!mv.parameter && s_.run_state_.valid && mv.kind != VarKind::State &&
      mv.kind != VarKind::DiscreteState)
    value = s_.run_state_.slots[mv.slot];
  s_.out() << m.display_name(v) << ": " << format_number(value) << '\n';
}

void CommandRunner::set_values(bool parameters) {
  const Model& m = model();
  auto& overrides = parameters ? s_.parameters_ : s_.initial_values_;
  if (cmd_.args.empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v) {
      const ModelVariable& mv = m.variables()[v];
      const bool wanted = parameters ? mv.parameter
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
    if (parameters && !mv.parameter) {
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
                         (mv.parameter ? std::string("a parameter; set it with 'par ") + name + ": ...'"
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
    changes.emplace_back(v, value);
  }
  for (auto [v, value] : changes) overrides[v] = value;
  for (int v : shows) show_value(v);
}

void CommandRunner::par() { set_values(true); }
void CommandRunner::init() { set_values(false); }

std::vector<int> CommandRunner::store_list() {
  const Model& m = model();
  std::vector<int> out;
  if (s_.store_.empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v) {
      const VarKind k = m.variables()[v].kind;
      if (k != VarKind::Parameter && k != VarKind::Time && !m.variables()[v].parameter)
        out.push_back(static_cast<int>(v));
    }
    return out;
  }
  for (const std::string& name : s_.store_) {
    std::string n = name, sys;
    if (auto open = name.find('['); open != std::string::npos) {
      n = name.substr(0, open);
      sys = name.substr(open + 1, name.size() - open - 2);
    }
    const int v = variable(n, sys, cmd_.offset, cmd_.verb.length());
    if (m.variables()[v].kind == VarKind::Time) continue;  // time is always stored
    out.push_back(v);
  }
  return out;
}

void CommandRunner::store() {
  if (cmd_.args.empty()) {
    if (s_.store_.empty()) {
      s_.out() << "store: every variable (no store list given)\n";
    } else {
      s_.out() << "store " << join(s_.store_, " ") << '\n';
    }
    return;
  }
  std::vector<std::string> names;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    if (ast::lower(word(i)) == "t") continue;  // time is always stored
    if (s_.model_) variable(i);  // reject unknown names now when we can
    names.push_back(word(i));
  }
  s_.store_ = names;
}

void CommandRunner::simu() {
  const Model& m = model();
  RunRequest req;
  if (cmd_.args.empty()) {
    if (!s_.last_run_)
      fail(cmd_.offset, "no simulation to repeat; give the interval: simu T0 T1 [DT]",
           cmd_.verb.length());
    req = *s_.last_run_;
  } else if (ast::lower(word(0)) == "cont") {
    need_args(2, 3);
    if (!s_.run_state_.valid)
      fail_arg(0, "nothing to continue; run 'simu T0 T1' first");
    req.resume = true;
    req.t0 = s_.run_state_.t;
    req.t1 = number(1);
    req.dt = cmd_.args.size() > 2 ? number(2) : (s_.last_run_ ? s_.last_run_->dt : 0);
    if (!(req.t1 > req.t0))
      fail_arg(1, "cont goes on to a later time than the last state's " + format_number(req.t0));
  } else {
    need_args(2, 3);
    req.t0 = number(0);
    req.t1 = number(1);
    if (cmd_.args.size() > 2) req.dt = number(2);
    if (!(req.t1 > req.t0)) fail_arg(1, "the final time must be after the start time");
  }
  if (!std::isfinite(req.t0) || !std::isfinite(req.t1)) fail(cmd_.offset, "times must be finite");
  if (req.dt < 0 || !std::isfinite(req.dt))
    fail_arg(std::min<size_t>(cmd_.args.size() - 1, req.resume ? 2 : 2), "the store interval must be positive");
  if (req.dt > 0 && (req.t1 - req.t0) / req.dt > 5e7)
    fail(cmd_.offset, "more than 50 million store points; choose a larger store interval",
         cmd_.verb.length());
  const std::vector<int> store = store_list();
  Simulator sim(m, s_.settings_);
  s_.interrupt_ = false;
  s_.simulating_ = true;
  std::optional<Results> result;
  {
    ProgressBar bar(req.t0, req.t1);
    sim.progress = [&](double t) { bar.update(t); };
    result = sim.run(s_.run_state_, s_.parameters_, s_.initial_values_, req, store, &s_.interrupt_);
  }
  Results& r = *result;
  s_.simulating_ = false;
  if (!req.resume) s_.last_run_ = req;
  const bool failed = r.failure.has_value();
  std::optional<Diagnostic> failure = r.failure;
  r.number = ++s_.run_count_;
  for (const auto* set : {&s_.parameters_, &s_.initial_values_})
    for (const auto& [var, value] : *set)
      if (value != m.variables()[var].default_value)
        r.changed.push_back(m.display_name(var) + " = " + format_number(value));
  std::sort(r.changed.begin(), r.changed.end());
  s_.runs_.push_back({r.number, std::make_shared<const Results>(std::move(r))});
  if (s_.runs_.size() > Session::kKeptRuns) s_.runs_.pop_front();
  if (failed) {
    UserError e;
    Diagnostic d = *failure;
    d.source = src_;
    d.offset = cmd_.offset;
    d.length = cmd_.verb.length();
    d.message = "simulation failed: " + d.message + "; the results up to there are kept";
    e.diagnostics.add(d);
    throw e;
  }
}

void CommandRunner::algor() {
  if (cmd_.args.empty()) {
    s_.out() << "algor " << method_name(s_.settings_.method);
    if (s_.settings_.step > 0) s_.out() << ' ' << format_number(s_.settings_.step);
    s_.out() << (is_fixed_step(s_.settings_.method)
                     ? (s_.settings_.step > 0 ? "  (fixed step)" : "  (fixed step: the store interval)")
                     : (s_.settings_.step > 0 ? "  (variable step, largest step)" : "  (variable step)"))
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
  s_.settings_.method = *m;
  s_.settings_.step = h;
}

void CommandRunner::error() {
  if (cmd_.args.empty()) {
    s_.out() << "error " << format_number(s_.settings_.rtol) << ' '
             << format_number(s_.settings_.atol) << "  (relative, absolute)\n";
    return;
  }
  need_args(1, 2);
  const double rel = number(0);
  const double abs = cmd_.args.size() > 1 ? number(1) : rel;
  if (!(rel > 0) || !std::isfinite(rel)) fail_arg(0, "the tolerance must be positive");
  if (!(abs > 0) || !std::isfinite(abs)) fail_arg(1, "the tolerance must be positive");
  s_.settings_.rtol = rel;
  s_.settings_.atol = abs;
}


void CommandRunner::disp() {
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "solver") {
    const Results* r = s_.results();
    if (!r) fail_arg(0, "no simulation has run yet");
    std::ostream& o = s_.out();
    const SolverSettings& st = r->settings;
    o << "method       " << method_name(st.method)
      << (is_fixed_step(st.method) ? " (fixed step " + format_number(st.step) + ")" : std::string())
      << '\n';
    if (!is_fixed_step(st.method))
      o << "tolerances   relative " << format_number(st.rtol) << ", absolute "
        << format_number(st.atol)
        << (st.step > 0 ? ", largest step " + format_number(st.step) : std::string()) << '\n';
    o << "interval     " << format_number(r->t_start) << " to " << format_number(r->t_end)
      << ", reached " << format_number(r->t_reached) << ", " << r->rows() << " points stored\n";
    o << "steps        " << r->stats.steps << '\n';
    o << "rhs evals    " << r->rhs_calls << " (solver count " << r->stats.rhs_evals << ")\n";
    o << "failures     " << r->stats.error_test_failures << " error test, "
      << r->stats.nonlinear_failures << " convergence\n";
    o << "last step    " << significant(r->stats.last_step, 6) << '\n';
    o << "restarts     " << r->stats.restarts << " (events: " << r->events.size() << ")\n";
    o << "wall time    " << significant(r->wall_seconds * 1e3, 4) << " ms\n";
    o << "status       " << (r->failure ? "failed: " + r->failure->message : std::string("completed"))
      << '\n';
    return;
  }
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "runs") {
    if (s_.runs_.empty()) s_.out() << "no runs\n";
    for (const StoredRun& run : s_.runs_) {
      const Results& r = *run.results;
      s_.out() << "run " << run.number << ": " << format_number(r.t_start) << " to "
               << format_number(r.t_reached) << ", " << method_name(r.settings.method)
               << (r.failure ? ", failed" : "");
      if (!r.changed.empty()) s_.out() << "; " << join(r.changed, ", ");
      s_.out() << (run.number == s_.runs_.back().number ? "  (latest)" : "") << '\n';
    }
    return;
  }
  if (cmd_.args.size() == 1 && ast::lower(word(0)) == "events") {
    const Results* r = s_.results();
    if (!r) fail_arg(0, "no simulation has run yet");
    if (r->events.empty()) s_.out() << "no events\n";
    for (const EventRecord& e : r->events)
      s_.out() << "t = " << significant(e.time, 15) << "  " << e.what << '\n';
    return;
  }
  const Model& m = model();
  std::vector<int> vars;
  if (cmd_.args.empty()) {
    for (size_t v = 0; v < m.variables().size(); ++v)
      if (m.variables()[v].kind != VarKind::Time) vars.push_back(static_cast<int>(v));
  } else {
    for (size_t i = 0; i < cmd_.args.size(); ++i) vars.push_back(variable(i));
  }
  for (int v : vars) {
    const ModelVariable& mv = m.variables()[v];
    double value = mv.default_value;
    bool known = mv.parameter || mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState;
    if (mv.parameter) {
      if (auto it = s_.parameters_.find(v); it != s_.parameters_.end()) value = it->second;
    } else if (s_.run_state_.valid) {
      value = s_.run_state_.slots[mv.slot];
      known = true;
    } else if (auto it = s_.initial_values_.find(v); it != s_.initial_values_.end()) {
      value = it->second;
    }
    if (!known && mv.kind == VarKind::Time) {
      known = s_.run_state_.valid;
      value = s_.run_state_.t;
    }
    s_.out() << m.display_name(v) << " = "
             << (known ? significant(value) : std::string("(not computed yet; run simu)")) << '\n';
  }
}

void CommandRunner::export_results() {
  need_args(1, 100000);
  const Results* r = s_.results();
  if (!r) fail(cmd_.offset, "nothing to export: no simulation has run yet", cmd_.verb.length());
  const std::string file = word(0);
  std::vector<int> columns;
  for (size_t i = 1; i < cmd_.args.size(); ++i) {
    if (ast::lower(word(i)) == ast::lower(r->time_name)) continue;  // always the first column
    const int v = variable(i);
    int column = -1;
    for (size_t c = 0; c < r->variables.size(); ++c)
      if (r->variables[c] == v) column = static_cast<int>(c);
    if (column < 0) {
      if (model().variables()[v].kind == VarKind::Time) continue;  // always the first column
      fail_arg(i, "'" + model().display_name(v) +
                      "' was not stored in the last run; add it to the store list and simulate again");
    }
    columns.push_back(column);
  }
  const fs::path path(file);
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  if (!out) fail_arg(0, "cannot write '" + file + "'" + (ec ? ": " + ec.message() : std::string()));
  if (ast::lower(path.extension().string()) == ".d")
    write_simnon(out, *r, columns);
  else
    write_csv(out, *r, columns);
  out.close();
  if (!out) fail_arg(0, "cannot write '" + file + "'");
}

void CommandRunner::freq() {
  need_args(1, 3);
  const Results* r = s_.results();
  if (!r) fail(cmd_.offset, "no simulation has run yet", cmd_.verb.length());
  const int v = variable(0);
  int column = -1;
  for (size_t c = 0; c < r->variables.size(); ++c)
    if (r->variables[c] == v) column = static_cast<int>(c);
  if (column < 0)
    fail_arg(0, "'" + model().display_name(v) + "' was not stored in the last run");
  const double from = cmd_.args.size() > 1 ? number(1) : r->t_start;
  const double to = cmd_.args.size() > 2 ? number(2) : r->t_reached;
  std::vector<double> t, y;
  for (size_t i = 0; i < r->rows(); ++i)
    if (r->time[i] >= from && r->time[i] <= to) {
      t.push_back(r->time[i]);
      y.push_back(r->at(i, static_cast<size_t>(column)));
    }
  std::string why;
  auto f = dominant_frequency(t, y, why);
  if (!f) fail_arg(0, why);
  const double two_pi = 2 * 3.14159265358979323846;
  s_.out() << "freq " << r->names[static_cast<size_t>(column)] << ": "
           << significant(f->crossings_omega, 6) << " rad/s (" << significant(f->crossings_omega / two_pi, 6)
           << " Hz) from " << f->crossings << " mean crossings; spectral peak "
           << significant(f->spectrum_omega, 6) << " rad/s (" << significant(f->spectrum_omega / two_pi, 6)
           << " Hz)\n";
}

void CommandRunner::list() {
  need_args(0, 1);
  if (cmd_.args.empty() || ast::lower(word(0)) == "sorted") {
    s_.out() << model().sorted_listing();
    return;
  }
  const std::string name = word(0);
  const fs::path path = find_system_file(name, cmd_.args[0].offset);
  std::string why;
  SourcePtr src = read_source_file(path.string(), why);
  if (!src) fail_arg(0, why);
  s_.out() << src->text();
  if (!src->text().empty() && src->text().back() != '\n') s_.out() << '\n';
}

void CommandRunner::help() {
  need_args(0, 1);
  if (cmd_.args.empty()) {
    for (const CommandInfo& c : command_table())
      s_.out() << "  " << c.usage << std::string(c.usage.size() < 34 ? 34 - c.usage.size() : 1, ' ')
               << c.summary << '\n';
    s_.out() << "  macro NAME [ARG ...] ... end     define a macro; run it by typing its name\n";
    if (!block_type_names().empty()) s_.out() << "blocks (syst NAME; help NAME describes one):\n" << block_list();
    return;
  }
  const std::string name = ast::lower(word(0));
  if (const CommandInfo* c = find_command(name); c || name == "macro") {
    // The command reference's own section, as docs/commands.md shows it.
    const std::string section = help_section(name);
    if (!section.empty())
      s_.out() << section;
    else
      s_.out() << c->usage << "\n  " << c->summary << '\n';
    return;
  }
  if (const BlockType* b = find_block_type(name)) {
    s_.out() << block_help(*b);  // generated from the block's declarations
    return;
  }
  std::vector<std::string> names;
  for (const CommandInfo& c : command_table()) names.emplace_back(c.name);
  for (const std::string& b : block_type_names()) names.push_back(b);
  fail_arg(0, "no command '" + name + "'" + did_you_mean(name, names));
}

// SAVE writes the current parameters and initial values as PAR and INIT
// commands; GET runs such a file (and only such commands), all or nothing.
void CommandRunner::save() {
  need_args(1, 1);
  const Model& m = model();
  fs::path path(word(0));
  if (!path.has_extension()) path += ".par";
  std::ostringstream text;
  text << "\" parameters and initial values, written by save; read them back with get\n";
  // Parameters first, then initial values.
  for (int pass = 0; pass < 2; ++pass)
  for (size_t v = 0; v < m.variables().size(); ++v) {
    const ModelVariable& mv = m.variables()[v];
    const bool state = mv.kind == VarKind::State || mv.kind == VarKind::DiscreteState;
    if (pass == 0 ? !mv.parameter : !state) continue;
    const auto& set = mv.parameter ? s_.parameters_ : s_.initial_values_;
    auto it = set.find(static_cast<int>(v));
    const double value = it != set.end() ? it->second : mv.default_value;
    text << (mv.parameter ? "par " : "init ") << m.qualified_name(static_cast<int>(v)) << ": "
         << format_number(value) << '\n';
  }
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out << text.str();
  out.close();
  if (!out) fail_arg(0, "cannot write '" + path.string() + "'");
}

void CommandRunner::get() {
  need_args(1, 1);
  model();
  std::string name = word(0);
  std::optional<fs::path> found = find_on_path(name, s_.search_path());
  if (!found && !fs::path(name).has_extension()) found = find_on_path(name + ".par", s_.search_path());
  if (!found) fail_arg(0, "cannot find '" + name + "' (nor " + name + ".par)");
  std::string why;
  SourcePtr src = read_source_file(found->string(), why);
  if (!src) fail_arg(0, why);
  Diagnostics diags;
  auto file = std::make_shared<const ast::CommandFile>(parse_command_file(src, diags));
  if (diags.has_errors()) throw UserError{diags};
  for (const ast::Command& c : file->commands)
    if (c.verb.key != "par" && c.verb.key != "init") {
      UserError e;
      e.diagnostics.error(src, c.offset, "a parameter file holds only PAR and INIT commands",
                          c.verb.length());
      throw e;
    }
  // All or nothing: a bad line leaves the settings as they were.
  const Overrides params = s_.parameters_, inits = s_.initial_values_;
  try {
    for (size_t i = 0; i < file->commands.size(); ++i) {
      CommandRunner r(s_, file->commands[i], src);
      r.execute();
    }
  } catch (const UserError&) {
    s_.parameters_ = params;
    s_.initial_values_ = inits;
    throw;
  }
}

void CommandRunner::let() {
  const std::string_view rest = std::string_view(src_->text()).substr(cmd_.rest_offset, cmd_.end - cmd_.rest_offset);
  const size_t eq = rest.find('=');
  std::string name(eq == std::string_view::npos ? rest : rest.substr(0, eq));
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
  if (!ast::is_identifier(name) || eq == std::string_view::npos)
    fail(cmd_.rest_offset, "expected LET name = expression");
  Diagnostics diags;
  auto expr = parse_expression(src_, cmd_.rest_offset + static_cast<uint32_t>(eq + 1), cmd_.end, diags);
  if (!expr) throw UserError{diags};
  s_.variables_[ast::lower(name)] = value_of(*expr);
}

void CommandRunner::write() {
  std::string line;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const ast::CommandArg& a = cmd_.args[i];
    std::string item;
    if (a.kind == ast::CommandArg::Kind::Quoted) {
      item = a.text;
    } else {
      // A word that is a number, an expression or a variable is shown as
      // its value; any other word as it is.
      Diagnostics quiet;
      auto expr = parse_expression(src_, a.offset, a.end, quiet);
      std::optional<double> v;
      if (expr)
        v = evaluate_constant(*expr, src_,
                              [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, src_, d); },
                              quiet);
      item = v ? significant(*v) : word(i);
    }
    line += (line.empty() ? "" : " ") + item;
  }
  s_.out() << line << '\n';
}

void CommandRunner::stop() {
  need_args(0, 0);
  s_.stopped_ = true;
}

}  // namespace clyde::interp
