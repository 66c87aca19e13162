// The interpreted three-link arm (the thesis listings ThreeLinkSys, MQValue
// and ConnectingSys, parsed and compiled to a tape) against the same model
// hand-coded in C++: time per right-hand-side evaluation, alone and inside
// CVODE runs with the same settings. Prints the ratios at the end. Also the
// system dyngen writes from scripts/thesis/three_link_sym.dh (`motion`, at
// build time: ThreeLinkGen.t, the figures' values as its defaults) in place
// of the three listings, counted against them (dyngen_three_link.sh).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <valgrind/callgrind.h>

#include "interpreter/run/model_ode.hpp"
#include "interpreter/session/session.hpp"
#include "tests/support/three_link.hpp"

namespace {

using namespace clyde;

// The thesis listings' arm, its right-hand side's tape interpreted (main()
// sets CLYDE_JIT=off unless the environment says otherwise), or compiled by
// the JIT (`native`).
struct Arm {
  std::ostringstream out, err;
  interp::Session session{out, err};
  interp::RunState state;
  explicit Arm(bool native = false) {
    setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
    if (!session.run_line("thesis_arm 0.5", "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
    std::string why;
    if (native && !interp::compile_native(session.model()->rhs(), &why)) {
      std::cerr << "the JIT: " << why << '\n';
      std::abort();
    }
    interp::prepare_run(*session.model(), state, session.parameters(), session.initial_values(), 0);
  }
};

Arm& arm() {
  static Arm a;
  return a;
}

Arm& arm_native() {
  static Arm a(true);
  return a;
}

// dyngen's ThreeLinkGen alone: M, Q and q'' by a written-out Cholesky.
struct Generated {
  std::ostringstream out, err;
  interp::Session session{out, err};
  interp::RunState state;
  Generated() {
    setenv("CLYDE_PATH", CLYDE_DYNGEN_SYSTEMS, 1);
    if (!session.run_line("syst ThreeLinkGen", "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
    interp::prepare_run(*session.model(), state, session.parameters(), session.initial_values(), 0);
  }
};

Generated& generated() {
  static Generated g;
  return g;
}

const double kState[6] = {0.3, -0.7, 0.4, 0.1, -0.2, 0.5};

// The parsed arm's right-hand side at kState.
void rhs_at_state(benchmark::State& st, Arm& a) {
  interp::ModelOde ode(*a.session.model(), a.state);
  double ydot[6];
  for (auto _ : st) {
    ode.rhs(0.0, kState, ydot);
    benchmark::DoNotOptimize(ydot);
  }
}

void BM_RhsInterpreted(benchmark::State& st) { rhs_at_state(st, arm()); }
BENCHMARK(BM_RhsInterpreted);

void BM_RhsNative(benchmark::State& st) { rhs_at_state(st, arm_native()); }
BENCHMARK(BM_RhsNative);

// The JIT compiling the right-hand side's tape (LLVM already loaded).
void BM_CompileRhs(benchmark::State& st) {
  arm_native();  // LLVM loaded
  for (auto _ : st) {
    interp::Tape t = arm().session.model()->rhs();
    t.seal();
    if (!interp::compile_native(t)) std::abort();
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_CompileRhs)->Unit(benchmark::kMillisecond);

void BM_RhsHandCoded(benchmark::State& st) {
  const test::ThreeLinkParams p = test::thesis_figures();
  const double torque[3] = {0, 0, 0};
  double ydot[6];
  for (auto _ : st) {
    benchmark::DoNotOptimize(kState);
    test::hand_coded_rhs(p, torque, kState, ydot);
    benchmark::DoNotOptimize(ydot);
  }
}
BENCHMARK(BM_RhsHandCoded);

class HandCodedOde final : public interp::OdeProblem {
 public:
  int rhs(double, const double* y, double* ydot) override {
    ++calls;
    test::hand_coded_rhs(p_, torque_, y, ydot);
    return 0;
  }
  int roots(double, const double*, double*) override { return 0; }
  long calls = 0;

 private:
  test::ThreeLinkParams p_ = test::thesis_figures();
  double torque_[3] = {0, 0, 0};
};

// Fig 3.5 from rest for 10 s with CVODE Adams at rtol 1e-8, atol 1e-10.
template <typename Ode>
void simulate(benchmark::State& st, Ode& ode) {
  interp::SolverSettings s;
  s.method = interp::Method::Adams;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  long evals = 0;
  for (auto _ : st) {
    double y[6] = {0, 0, 0, 0, 0, 0};
    auto integ = interp::Integrator::create(s, ode, 6, 0);
    integ->start(0, y);
    double t = 0;
    for (int k = 1; k <= 1000; ++k) integ->advance(k * 0.01, 10, t, y);
    evals += integ->stats().rhs_evals;
    benchmark::DoNotOptimize(y);
  }
  st.counters["rhs_per_run"] = static_cast<double>(evals) / static_cast<double>(st.iterations());
  st.counters["ns_per_rhs"] = benchmark::Counter(
      static_cast<double>(evals) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SimulateInterpreted(benchmark::State& st) {
  interp::ModelOde ode(*arm().session.model(), arm().state);
  simulate(st, ode);
}
BENCHMARK(BM_SimulateInterpreted)->Unit(benchmark::kMillisecond);

void BM_SimulateHandCoded(benchmark::State& st) {
  HandCodedOde ode;
  simulate(st, ode);
}
BENCHMARK(BM_SimulateHandCoded)->Unit(benchmark::kMillisecond);

// Fig 3.5 from rest for 10 s with CVODE BDF at rtol 1e-10, atol 1e-10: the
// Newton matrix from the tapes' automatic differentiation (parsed), from
// CVODE's difference quotients (parsed, as before; the hand-coded model has
// no other).
template <typename Ode>
void simulate_bdf(benchmark::State& st, Ode& ode, bool problem_jacobian,
                  bool second_order = true) {
  interp::SolverSettings s;
  s.second_order_newton = second_order;
  if (!second_order) s.jacobian_max_steps = 51;  // CVODE's default, as before
  s.method = interp::Method::Bdf;
  s.rtol = 1e-10;
  s.atol = 1e-10;
  s.problem_jacobian = problem_jacobian;
  long evals = 0, steps = 0, jacobians = 0;
  for (auto _ : st) {
    double y[6] = {0, 0, 0, 0, 0, 0};
    auto integ = interp::Integrator::create(s, ode, 6, 0);
    integ->start(0, y);
    double t = 0;
    for (int k = 1; k <= 1000; ++k) integ->advance(k * 0.01, 10, t, y);
    evals += integ->stats().rhs_evals;
    steps += integ->stats().steps;
    jacobians += integ->stats().jacobian_evals;
    benchmark::DoNotOptimize(y);
  }
  const double runs = static_cast<double>(st.iterations());
  st.counters["rhs_per_run"] = static_cast<double>(evals) / runs;
  st.counters["steps_per_run"] = static_cast<double>(steps) / runs;
  st.counters["jacobians_per_run"] = static_cast<double>(jacobians) / runs;
}

void BM_BdfInterpretedAd(benchmark::State& st) {
  interp::ModelOde ode(*arm().session.model(), arm().state);
  simulate_bdf(st, ode, true);
}
BENCHMARK(BM_BdfInterpretedAd)->Unit(benchmark::kMillisecond);

// Issue 10's case: the tapes' AD Jacobian, the right-hand side compiled.
void BM_BdfNativeAd(benchmark::State& st) {
  interp::ModelOde ode(*arm_native().session.model(), arm_native().state);
  simulate_bdf(st, ode, true);
}
BENCHMARK(BM_BdfNativeAd)->Unit(benchmark::kMillisecond);

// As BM_BdfInterpretedAd with the whole 6 x 6 LU instead of the Schur
// complement of the velocities' three and CVODE's 51 steps at most between
// Jacobians (as before second_order_lu).
void BM_BdfInterpretedAdWhole(benchmark::State& st) {
  interp::ModelOde ode(*arm().session.model(), arm().state);
  simulate_bdf(st, ode, true, false);
}
BENCHMARK(BM_BdfInterpretedAdWhole)->Unit(benchmark::kMillisecond);

void BM_BdfInterpretedDq(benchmark::State& st) {
  interp::ModelOde ode(*arm().session.model(), arm().state);
  simulate_bdf(st, ode, false);
}
BENCHMARK(BM_BdfInterpretedDq)->Unit(benchmark::kMillisecond);

void BM_BdfHandCoded(benchmark::State& st) {
  HandCodedOde ode;
  simulate_bdf(st, ode, true);
}
BENCHMARK(BM_BdfHandCoded)->Unit(benchmark::kMillisecond);

// The prompt's loop: change a parameter, simulate again -- the time from
// `par` to the end of `simu 0 10` on the thesis arm (SIMNON's default
// tolerance 1e-6, 1001 stored points), nothing re-parsed.
void BM_ParThenSimu(benchmark::State& st) {
  Arm& a = arm();
  if (!a.session.run_line("error 1e-6", "bench", 1)) std::abort();
  double m3 = 0.5;
  for (auto _ : st) {
    m3 = m3 == 0.5 ? 0.4 : 0.5;
    const std::string par = "par m3: " + std::to_string(m3);
    if (!a.session.run_line(par, "bench", 1) || !a.session.run_line("simu 0 10", "bench", 2)) {
      std::cerr << a.err.str();
      std::abort();
    }
  }
}
BENCHMARK(BM_ParThenSimu)->Unit(benchmark::kMillisecond);

// Collects the real time per iteration to print the ratios: of each
// benchmark's fastest repetition, the one least disturbed by the rest of a
// shared machine. On a noisy host: --benchmark_repetitions=30
// --benchmark_enable_random_interleaving=true (the repetitions of the cases
// alternate, so a slow spell falls on all of them).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.run_name.str();
      const double t = r.GetAdjustedRealTime();
      if (!times.count(name) || t < times[name]) times[name] = t;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;
};

}  // namespace

// `three_link_bench --count CASE RUNS`: RUNS simulations of one BDF case
// (bdf-ad, bdf-dq, bdf-hand; bdf-ad-whole: bdf-ad with the whole LU, not
// the Schur complement, and CVODE's 51 steps between Jacobians; bdf-ad-gen:
// bdf-ad on ThreeLinkGen), of Fig. 3.5 at the figures' settings (dopri,
// dopri-gen), or RUNS right-hand sides (rhs: parsed, rhs-hand: hand-coded,
// rhs-gen: ThreeLinkGen), and nothing else,
// for counting instructions under callgrind (deterministic, unlike time on
// a shared machine).
int count(const std::string& which, int runs) {
  const bool gen = which.size() > 4 && which.substr(which.size() - 4) == "-gen";
  auto parsed_ode = [&]() {
    return gen ? interp::ModelOde(*generated().session.model(), generated().state)
               : interp::ModelOde(*arm().session.model(), arm().state);
  };
  if (which == "rhs" || which == "rhs-hand" || which == "rhs-gen") {
    // RUNS right-hand sides at kState, parsed (listings or dyngen's) or hand-coded.
    interp::ModelOde parsed = parsed_ode();
    const test::ThreeLinkParams p = test::thesis_figures();
    const double torque[3] = {0, 0, 0};
    double ydot[6];
    parsed.rhs(0.0, kState, ydot);  // the first call out of the count
    CALLGRIND_TOGGLE_COLLECT;
    for (int r = 0; r < runs; ++r) {
      benchmark::DoNotOptimize(kState);
      if (which != "rhs-hand")
        parsed.rhs(0.0, kState, ydot);
      else
        test::hand_coded_rhs(p, torque, kState, ydot);
      benchmark::DoNotOptimize(ydot);
    }
    CALLGRIND_TOGGLE_COLLECT;
    return 0;
  }
  interp::SolverSettings s;
  s.method = interp::Method::Bdf;
  s.rtol = s.atol = 1e-10;
  s.problem_jacobian = which == "bdf-ad" || which == "bdf-ad-whole" || which == "bdf-ad-gen";
  s.second_order_newton = which != "bdf-ad-whole";
  if (which == "bdf-ad-whole") s.jacobian_max_steps = 51;
  // The figures' own settings (scripts/thesis/thesis_arm.t): dopri45 at
  // 1e-12, 1e-14.
  if (which == "dopri" || which == "dopri-gen") {
    s.method = interp::Method::Dopri45;
    s.rtol = 1e-12;
    s.atol = 1e-14;
  }
  interp::ModelOde parsed = parsed_ode();
  HandCodedOde hand;
  interp::OdeProblem& ode = which == "bdf-hand" ? static_cast<interp::OdeProblem&>(hand) : parsed;
  if (which != "bdf-ad" && which != "bdf-dq" && which != "bdf-hand" && which != "bdf-ad-whole" &&
      which != "bdf-ad-gen" && which != "dopri" && which != "dopri-gen")
    return 2;
  // A first evaluation out of the count: with CLYDE_JIT=now it compiles the
  // tape, so the count is of native runs.
  double ydot[6];
  ode.rhs(0.0, kState, ydot);
  CALLGRIND_TOGGLE_COLLECT;
  for (int r = 0; r < runs; ++r) {
    double y[6] = {0, 0, 0, 0, 0, 0};
    auto integ = interp::Integrator::create(s, ode, 6, 0);
    integ->start(0, y);
    double t = 0;
    for (int k = 1; k <= 1000; ++k) integ->advance(k * 0.01, 10, t, y);
    benchmark::DoNotOptimize(y);
  }
  CALLGRIND_TOGGLE_COLLECT;
  return 0;
}

int main(int argc, char** argv) {
  setenv("CLYDE_JIT", "off", 0);  // interpreted unless the caller says
  if (argc == 4 && std::string(argv[1]) == "--count") return count(argv[2], std::atoi(argv[3]));
  if (argc == 2 && (std::string(argv[1]) == "--list" || std::string(argv[1]) == "--list-gen")) {
    // the right-hand side's tape: the listings' or ThreeLinkGen's
    const interp::Tape& rhs = std::string(argv[1]) == "--list" ? arm().session.model()->rhs()
                                                               : generated().session.model()->rhs();
    std::cout << interp::disassemble(rhs) << rhs.size() << " instructions\n";
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto ratio = [&](const char* a, const char* b) {
    if (reporter.times.count(a) && reporter.times.count(b))
      std::cout << a << " / " << b << " = " << reporter.times[a] / reporter.times[b] << '\n';
  };
  ratio("BM_RhsInterpreted", "BM_RhsHandCoded");
  ratio("BM_RhsNative", "BM_RhsHandCoded");
  ratio("BM_SimulateInterpreted", "BM_SimulateHandCoded");
  ratio("BM_BdfInterpretedAd", "BM_BdfHandCoded");
  ratio("BM_BdfNativeAd", "BM_BdfHandCoded");
  ratio("BM_BdfInterpretedDq", "BM_BdfHandCoded");
  ratio("BM_BdfInterpretedAd", "BM_BdfInterpretedAdWhole");
  benchmark::Shutdown();
}
