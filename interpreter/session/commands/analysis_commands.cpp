// Linear analysis at the prompt: LINEARIZE (A, B, C, D between chosen
// inputs and outputs), DISP LINEAR, POLES, ZEROS, BODE, STEP and IMPULSE.
// Each analysis command linearises on demand when no linearisation was made
// for the present model and settings, and a channel that is a native
// block's own and known in closed form is answered from its transfer
// function. Frequency and time responses are kept as runs.
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>

#include "interpreter/analysis/bode.hpp"
#include "interpreter/analysis/complex_list.hpp"
#include "interpreter/analysis/linearise.hpp"
#include "interpreter/analysis/poles.hpp"
#include "interpreter/analysis/response_results.hpp"
#include "interpreter/analysis/time_response.hpp"
#include "interpreter/analysis/zeros.hpp"
#include "interpreter/session/command_runner.hpp"
#include "interpreter/session/linear_analysis.hpp"
#include "interpreter/text/suggest.hpp"

namespace clyde::interp {

namespace {

// Digits of poles, zeros and matrices: what a differenced Jacobian keeps.
constexpr int kAnalysisDigits = 8;
// How many poles and zeros a transfer function known in closed form (with
// infinitely many) gives when not told.
constexpr int kAnalyticCount = 10;
// Modes of the finite realisation step and impulse use for such a block
// unless told (`modes N`).
constexpr int kAnalyticModes = 20;
constexpr int kMaxAnalyticModes = 200;

std::string names_of(const Model& m, const std::vector<int>& vars) {
  std::vector<std::string> out;
  for (int v : vars) out.push_back(m.display_name(v));
  return out.empty() ? std::string("none") : join(out, " ");
}

// The block (index into Model::blocks()) whose transfer function covers
// the channel, with the channel as indices into its response's inputs()
// and outputs(); -1 when none does. Matched by slot: an input of the
// channel is the block's own input only if nothing connects it.
int analytic_channel(const Model& m, const std::vector<int>& inputs, const std::vector<int>& outputs,
                     std::vector<int>& in_index, std::vector<int>& out_index) {
  if (inputs.empty() || outputs.empty()) return -1;
  for (size_t b = 0; b < m.blocks().size(); ++b) {
    const BlockInstance& bi = m.blocks()[b];
    const AnalyticResponse* g = bi.block->analytic();
    if (!g) continue;
    auto map = [&](const std::vector<int>& vars, const std::vector<int>& own, std::vector<int>& to) {
      to.clear();
      for (int v : vars) {
        if (m.variables()[v].system != bi.system) return false;
        const auto it = std::find_if(own.begin(), own.end(), [&](int k) {
          return bi.slots[static_cast<size_t>(k)] == m.variables()[v].slot;
        });
        if (it == own.end()) return false;
        to.push_back(static_cast<int>(it - own.begin()));
      }
      return true;
    };
    if (map(inputs, g->inputs(), in_index) && map(outputs, g->outputs(), out_index))
      return static_cast<int>(b);
  }
  return -1;
}

// A right-aligned table of a matrix with its row and column names.
void print_matrix(std::ostream& o, const std::string& title, const Eigen::MatrixXd& M,
                  const std::vector<std::string>& rows, const std::vector<std::string>& cols) {
  o << title;
  if (M.size() == 0) {
    o << " (empty: " << M.rows() << " x " << M.cols() << ")\n";
    return;
  }
  o << '\n';
  size_t first = 0;
  for (const std::string& r : rows) first = std::max(first, r.size());
  std::vector<std::vector<std::string>> cells(static_cast<size_t>(M.rows()));
  std::vector<size_t> width(cols.size());
  for (size_t j = 0; j < cols.size(); ++j) width[j] = cols[j].size();
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      cells[static_cast<size_t>(i)].push_back(format_number(M(i, j) + 0.0, kAnalysisDigits));
      width[static_cast<size_t>(j)] = std::max(width[static_cast<size_t>(j)], cells[static_cast<size_t>(i)].back().size());
    }
  auto pad = [](const std::string& s, size_t w) { return std::string(w - std::min(w, s.size()), ' ') + s; };
  o << "  " << std::string(first, ' ');
  for (size_t j = 0; j < cols.size(); ++j) o << "  " << pad(cols[j], width[j]);
  o << '\n';
  for (size_t i = 0; i < rows.size(); ++i) {
    o << "  " << rows[i] << std::string(first - rows[i].size(), ' ');
    for (size_t j = 0; j < cols.size(); ++j) o << "  " << pad(cells[i][j], width[j]);
    o << '\n';
  }
}

}  // namespace

std::shared_ptr<const LinearAnalysis> CommandRunner::make_linear(std::vector<int> inputs,
                                                                  std::vector<int> outputs,
                                                                  std::string chosen) {
  const Model& m = model();
  std::string why;
  std::optional<LinearModel> lm =
      linearise(m, s_.parameters(), s_.initial_values(), inputs, outputs, why);
  if (!lm) fail(cmd_.offset, "cannot linearise: " + why, cmd_.verb.length());
  // A non-finite derivative (sqrt(x) at x = 0) would make every answer
  // meaningless, and eigenvalue iterations on NaN do not converge: say which.
  const std::vector<std::string>* rows[] = {&lm->states, &lm->states, &lm->outputs, &lm->outputs};
  const std::vector<std::string>* cols[] = {&lm->states, &lm->inputs, &lm->states, &lm->inputs};
  const Eigen::MatrixXd* mats[] = {&lm->ss.A, &lm->ss.B, &lm->ss.C, &lm->ss.D};
  const char* const prefix[] = {"d", "d", "", ""};
  for (int k = 0; k < 4; ++k)
    for (Eigen::Index i = 0; i < mats[k]->rows(); ++i)
      for (Eigen::Index j = 0; j < mats[k]->cols(); ++j)
        if (!std::isfinite((*mats[k])(i, j)))
          fail(cmd_.offset,
               std::string("cannot linearise here: the derivative of ") + prefix[k] +
                   (*rows[k])[static_cast<size_t>(i)] + (k < 2 ? "/dt" : "") + " with respect to " +
                   (*cols[k])[static_cast<size_t>(j)] + " is " + format_number((*mats[k])(i, j)) +
                   " at the initial values",
               cmd_.verb.length());
  auto a = std::make_shared<LinearAnalysis>();
  a->model = &m;
  a->linear = std::move(*lm);
  a->analytic_block = analytic_channel(m, inputs, outputs, a->analytic_inputs, a->analytic_outputs);
  a->inputs = std::move(inputs);
  a->outputs = std::move(outputs);
  a->chosen = std::move(chosen);
  s_.set_linear(a);
  return a;
}

void CommandRunner::report_linear(const LinearAnalysis& a, const std::string& prefix) {
  std::ostream& o = s_.out();
  const int n = a.linear.order();
  o << prefix << n << (n == 1 ? " state, " : " states, ") << a.chosen << '\n';
  if (a.analytic_block >= 0) {
    const Model& m = model();
    const auto& sys = m.systems()[static_cast<size_t>(m.blocks()[static_cast<size_t>(a.analytic_block)].system)];
    o << "the channel is block " << sys->name
      << "'s own: poles, zeros, bode, step and impulse answer from its transfer function\n";
  }
}

std::shared_ptr<const LinearAnalysis> CommandRunner::current_linear() {
  const Model& m = model();
  if (s_.linear_current()) return s_.linear();
  // The channel of the last linearisation of this model, else the defaults.
  const std::shared_ptr<const LinearAnalysis>& old = s_.linear();
  std::shared_ptr<const LinearAnalysis> a;
  if (old && old->model == &m)
    a = make_linear(old->inputs, old->outputs, old->chosen);
  else {
    std::vector<int> inputs, outputs;
    std::string chosen = default_channel(inputs, outputs);
    a = make_linear(std::move(inputs), std::move(outputs), std::move(chosen));
  }
  report_linear(*a, "linearize: ");
  return a;
}

std::string CommandRunner::default_channel(std::vector<int>& inputs, std::vector<int>& outputs) {
  const Model& m = model();
  std::string in_note, out_note;
  if (inputs.empty()) {
    for (int v : m.io().inputs)
      if (m.variables()[static_cast<size_t>(v)].free_input()) inputs.push_back(v);
    in_note = inputs.empty() ? " (no unconnected input; name a parameter as one)"
                             : " (the unconnected inputs)";
  }
  if (outputs.empty()) {
    outputs = m.io().outputs;
    out_note = " (the OUTPUT variables)";
    if (outputs.empty()) {
      outputs = m.io().states;
      out_note = " (the states: no OUTPUT variables)";
    }
  }
  return "inputs " + names_of(m, inputs) + in_note + ", outputs " + names_of(m, outputs) + out_note;
}

void CommandRunner::linearize() {
  const Model& m = model();
  std::vector<int> inputs, outputs;
  size_t arrow = cmd_.args.size();
  for (size_t i = 0; i < cmd_.args.size(); ++i)
    if (cmd_.args[i].kind == ast::CommandArg::Kind::Word && word(i) == "->") {
      if (arrow != cmd_.args.size()) fail_arg(i, "a second '->': expected INPUTS -> OUTPUTS");
      arrow = i;
    }
  if (arrow == cmd_.args.size() && !cmd_.args.empty())
    fail(cmd_.end, "expected '->' between the inputs and the outputs (linearize INPUTS -> OUTPUTS)");
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    if (i == arrow) continue;
    const int v = variable(i);
    const ModelVariable& mv = m.variables()[static_cast<size_t>(v)];
    if (i < arrow) {
      if (!mv.settable_by_par())
        fail_arg(i, "'" + word(i) + "' is " +
                        (mv.kind == VarKind::Input ? std::string("an input connected from another system")
                                                   : "not a parameter or an input") +
                        "; an input of the linearisation is a parameter or an unconnected input");
      if (std::find(inputs.begin(), inputs.end(), v) != inputs.end()) fail_arg(i, "named twice");
      inputs.push_back(v);
    } else {
      if (mv.kind == VarKind::Time) fail_arg(i, "'" + word(i) + "' is the time, not an output");
      if (std::find(outputs.begin(), outputs.end(), v) != outputs.end()) fail_arg(i, "named twice");
      outputs.push_back(v);
    }
  }
  const std::string chosen = default_channel(inputs, outputs);
  report_linear(*make_linear(std::move(inputs), std::move(outputs), chosen), "");
}

void CommandRunner::disp_linear() {
  const std::shared_ptr<const LinearAnalysis> a = current_linear();
  const LinearModel& lm = a->linear;
  std::ostream& o = s_.out();
  o << "about the initial values and parameters at t = 0, by " << lm.method << '\n';
  print_matrix(o, "A", lm.ss.A, lm.states, lm.states);
  print_matrix(o, "B", lm.ss.B, lm.states, lm.inputs);
  print_matrix(o, "C", lm.ss.C, lm.outputs, lm.states);
  print_matrix(o, "D", lm.ss.D, lm.outputs, lm.inputs);
}

const AnalyticResponse* CommandRunner::analytic(const LinearAnalysis& a) {
  if (a.analytic_block < 0) return nullptr;
  // Its answers hold for the parameters of its last start(): start it (and
  // the model) at the present settings.
  std::string why;
  operating_point(model(), s_.parameters(), s_.initial_values(), why);
  if (!why.empty()) fail(cmd_.offset, "cannot start the model: " + why, cmd_.verb.length());
  return model().blocks()[static_cast<size_t>(a.analytic_block)].block->analytic();
}

int CommandRunner::count_arg(size_t i) {
  const double n = number(i);
  if (!(n >= 1 && n <= 1e6 && n == std::floor(n))) fail_arg(i, "expected a whole number from 1 to 1000000");
  return static_cast<int>(n);
}

std::vector<std::complex<double>> CommandRunner::pole_values(const LinearAnalysis& a, int count) {
  std::vector<std::complex<double>> p;
  if (const AnalyticResponse* g = analytic(a)) {
    p = g->poles((count > 0 ? count : kAnalyticCount) + 1);  // + 1: a pair cut in two is kept whole
    if (count < 0) p = first_values(p, kAnalyticCount);
  } else {
    p = interp::poles(a.linear.ss.A);
  }
  return count > 0 ? first_values(p, count) : p;
}

std::vector<std::complex<double>> CommandRunner::zero_values(const LinearAnalysis& a, int count) {
  std::vector<std::complex<double>> z;
  if (const AnalyticResponse* g = analytic(a)) {
    if (a.inputs.size() != 1 || a.outputs.size() != 1)
      fail(cmd_.offset,
           "a transfer function's zeros are found channel by channel: choose one input and one "
           "output with linearize INPUT -> OUTPUT",
           cmd_.verb.length());
    z = g->zeros(a.analytic_outputs[0], a.analytic_inputs[0], (count > 0 ? count : kAnalyticCount) + 1);
    if (count < 0) z = first_values(z, kAnalyticCount);
  } else {
    std::string why;
    auto found = transmission_zeros(a.linear.ss, why);
    if (!found) fail(cmd_.offset, why + "; choose the channel with linearize INPUTS -> OUTPUTS", cmd_.verb.length());
    z = std::move(*found);
  }
  return count > 0 ? first_values(z, count) : z;
}

void CommandRunner::poles() {
  need_args(0, 1);
  const int count = cmd_.args.empty() ? -1 : count_arg(0);
  const std::vector<std::complex<double>> p = pole_values(*current_linear(), count);
  if (p.empty()) s_.out() << "no poles (the model has no continuous states)\n";
  for (const std::string& line : complex_lines(p, kAnalysisDigits)) s_.out() << line << '\n';
}

void CommandRunner::zeros() {
  need_args(0, 1);
  const int count = cmd_.args.empty() ? -1 : count_arg(0);
  const std::vector<std::complex<double>> z = zero_values(*current_linear(), count);
  if (z.empty()) s_.out() << "no finite zeros\n";
  for (const std::string& line : complex_lines(z, kAnalysisDigits)) s_.out() << line << '\n';
}

void CommandRunner::pzmap() {
  need_args(0, 1);
  const int count = cmd_.args.empty() ? -1 : count_arg(0);
  const std::shared_ptr<const LinearAnalysis> a = current_linear();
  const std::vector<std::complex<double>> p = pole_values(*a, count), z = zero_values(*a, count);
  keep_response(pole_zero_results(p, z), "pole-zero map, " + count_text(static_cast<long long>(p.size()), "pole") +
                                             " and " + count_text(static_cast<long long>(z.size()), "zero"));
}

void CommandRunner::need_channel(const LinearAnalysis& a) {
  if (a.inputs.empty())
    fail(cmd_.offset,
         "the linear model has no inputs: name one (a parameter or an unconnected input) with "
         "linearize INPUTS -> OUTPUTS",
         cmd_.verb.length());
  if (a.outputs.empty())
    fail(cmd_.offset, "the linear model has no outputs: name them with linearize INPUTS -> OUTPUTS",
         cmd_.verb.length());
}

void CommandRunner::keep_response(Results r, const std::string& what) {
  r.analysis = what;
  const std::shared_ptr<const Results> kept = s_.keep(std::move(r));
  s_.out() << "run " << kept->number << ": " << what << "; columns " << kept->time_name;
  for (const std::string& n : kept->names) s_.out() << ' ' << n;
  s_.out() << '\n';
}

void CommandRunner::bode() {
  need_args(2, 3);
  const double w0 = number(0), w1 = number(1);
  if (!(w0 > 0 && std::isfinite(w0))) fail_arg(0, "the lowest frequency must be above 0 (rad/s)");
  if (!(w1 > w0 && std::isfinite(w1))) fail_arg(1, "the highest frequency must be above the lowest");
  const int n = cmd_.args.size() > 2 ? count_arg(2) : 300;
  if (n < 2) fail_arg(2, "a Bode plot needs at least 2 frequencies");
  const std::shared_ptr<const LinearAnalysis> a = current_linear();
  need_channel(*a);
  const std::vector<double> omega = log_grid(w0, w1, n);
  std::vector<Eigen::MatrixXcd> G;
  G.reserve(omega.size());
  std::string source;
  if (const AnalyticResponse* g = analytic(*a)) {
    for (double w : omega) {
      Eigen::MatrixXcd Gw(a->analytic_outputs.size(), a->analytic_inputs.size());
      for (size_t i = 0; i < a->analytic_outputs.size(); ++i)
        for (size_t j = 0; j < a->analytic_inputs.size(); ++j)
          Gw(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              g->response(a->analytic_outputs[i], a->analytic_inputs[j], {0.0, w});
      G.push_back(std::move(Gw));
    }
    source = ", from the transfer function";
  } else {
    G = FrequencyResponse(a->linear.ss).along(omega);
  }
  keep_response(bode_results(a->linear, omega, G),
                "bode of " + join(a->linear.outputs, " ") + " <- " + join(a->linear.inputs, " ") +
                    ", " + std::to_string(n) + " frequencies from " + format_number(w0) + " to " +
                    format_number(w1) + " rad/s" + source);
}

void CommandRunner::time_response(bool impulse) {
  need_args(1, 4);
  // `modes N` last: the modes of a closed-form block's realisation.
  size_t plain = cmd_.args.size();
  int modes = kAnalyticModes;
  for (size_t i = 1; i < cmd_.args.size(); ++i)
    if (cmd_.args[i].kind == ast::CommandArg::Kind::Word && word(i) == "modes") {
      if (i + 2 != cmd_.args.size()) fail_arg(i, "expected 'modes N' at the end: modes and a count");
      modes = count_arg(i + 1);
      if (modes > kMaxAnalyticModes)
        fail_arg(i + 1, "at most " + std::to_string(kMaxAnalyticModes) +
                            " modes (each adds two states to the realisation)");
      plain = i;
    }
  if (plain > 2)
    fail_arg(2, "unexpected argument (usage: " + std::string(impulse ? "impulse" : "step") +
                    " T1 [DT] [modes N])");
  const double t1 = number(0);
  if (!(t1 > 0 && std::isfinite(t1))) fail_arg(0, "the final time must be above 0");
  // As simu: 1000 intervals unless DT is given; then as many as make the
  // step at most DT, so that the last point is T1.
  int intervals = 1000;
  if (plain > 1) {
    const double dt = number(1);
    if (!(dt > 0 && dt <= t1)) fail_arg(1, "the interval DT must be above 0 and at most T1");
    const double n = std::ceil(t1 / dt * (1 - 1e-12));
    if (!(n <= 1e6)) fail_arg(1, "DT is too small: more than 1000000 points");
    intervals = static_cast<int>(n);
  }
  const std::shared_ptr<const LinearAnalysis> a = current_linear();
  need_channel(*a);
  LinearModel lm = a->linear;
  std::string source;
  if (const AnalyticResponse* g = analytic(*a)) {
    // A finite realisation of the block's G, its channel picked out.
    const StateSpace full = g->modal_realisation(modes);
    lm.ss.A = full.A;
    lm.ss.B.resize(full.A.rows(), static_cast<Eigen::Index>(a->analytic_inputs.size()));
    lm.ss.C.resize(static_cast<Eigen::Index>(a->analytic_outputs.size()), full.A.rows());
    lm.ss.D.resize(lm.ss.C.rows(), lm.ss.B.cols());
    for (size_t j = 0; j < a->analytic_inputs.size(); ++j)
      lm.ss.B.col(static_cast<Eigen::Index>(j)) = full.B.col(a->analytic_inputs[j]);
    for (size_t i = 0; i < a->analytic_outputs.size(); ++i) {
      lm.ss.C.row(static_cast<Eigen::Index>(i)) = full.C.row(a->analytic_outputs[i]);
      for (size_t j = 0; j < a->analytic_inputs.size(); ++j)
        lm.ss.D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            full.D(a->analytic_outputs[i], a->analytic_inputs[j]);
    }
    source = ", by " + g->realisation_description(modes);
  } else if (plain < cmd_.args.size()) {
    fail_arg(plain, "'modes N' is for a block whose transfer function is known in closed form "
                    "(beam_exact); this channel's model has its own states");
  }
  const TimeResponse tr =
      impulse ? impulse_response(lm.ss, t1, intervals) : step_response(lm.ss, t1, intervals);
  keep_response(time_results(lm, tr),
                std::string(impulse ? "impulse" : "step") + " response of " + join(lm.outputs, " ") +
                    " <- " + join(lm.inputs, " ") + ", 0 to " + format_number(t1) + ", " +
                    std::to_string(tr.t.size()) + " points" + source);
}

void CommandRunner::step() { time_response(false); }
void CommandRunner::impulse() { time_response(true); }

}  // namespace clyde::interp
