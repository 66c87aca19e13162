// The spring beam of thesis chapter 5 (`springbeam(n)`): the cost of one
// right-hand-side evaluation (the articulated-body dynamics of n parts,
// through the model) and of simulating with dopri45 at `error 1e-8`, whose
// steps grow with the chain's highest natural frequency (~n^2); and, with
// material damping (`eta`) that lets the stiff modes die out, one simulated
// second with bdf.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <valgrind/callgrind.h>

#include "blocks/registry.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/run/simulator.hpp"
#include "interpreter/session/session.hpp"

namespace {

using namespace clyde;

struct Beam {
  std::ostringstream out, err;
  interp::Session session{out, err};
  explicit Beam(int n, const char* method = "dopri45") {
    blocks::register_all();
    command("syst springbeam(" + std::to_string(n) + ")");
    command("store ey");
    command(std::string("algor ") + method);
    command("error 1e-8");
  }
  void command(const std::string& line) {
    if (!session.run_line(line, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
};

void BM_BeamRhs(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  Beam beam(n);
  interp::RunState state;
  const interp::Model& m = *beam.session.model();
  if (std::string e = interp::prepare_run(m, state, {}, {}, 0); !e.empty()) {
    std::cerr << e << '\n';
    std::abort();
  }
  interp::ModelOde ode(m, state);
  std::vector<double> y(2 * static_cast<size_t>(n)), ydot(y.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = 1e-3 * static_cast<double>(i % 7) - 3e-3;
  for (auto _ : st) {
    ode.rhs(0.0, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_BeamRhs)->Arg(2)->Arg(4)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);

// Released straight under gravity, as in section 5.4, for `span` seconds;
// reports the steps a simulated second takes.
void BM_BeamSimulate(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const double span = n <= 4 ? 0.1 : 0.002;
  Beam beam(n);
  long steps = 0, evals = 0;
  for (auto _ : st) {
    beam.command("simu 0 " + std::to_string(span) + " 0.001");
    steps += beam.session.results()->stats.steps;
    evals += beam.session.results()->stats.rhs_evals;
  }
  const double runs = static_cast<double>(st.iterations());
  st.counters["steps_per_s"] = static_cast<double>(steps) / runs / span;
  st.counters["rhs_per_s"] = static_cast<double>(evals) / runs / span;
}
BENCHMARK(BM_BeamSimulate)->Arg(2)->Arg(4)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

// Released straight under gravity, with eta = 10^-range(1) s: one simulated
// second with bdf at `error 1e-8`.
void BM_BeamDampedBdf(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  Beam beam(n, "bdf");
  beam.command("par eta: 1e-" + std::to_string(st.range(1)));
  long steps = 0, evals = 0;
  for (auto _ : st) {
    beam.command("simu 0 1 0.001");
    steps += beam.session.results()->stats.steps;
    evals += beam.session.results()->stats.rhs_evals;
  }
  const double runs = static_cast<double>(st.iterations());
  st.counters["steps_per_s"] = static_cast<double>(steps) / runs;
  st.counters["rhs_per_s"] = static_cast<double>(evals) / runs;
}
// The same through the simulator, choosing the Newton matrix: range(2) = 1
// the model's own Jacobian (automatic differentiation of the tapes, the
// block's units differenced or its own), 0 CVODE's difference quotients
// (as before it existed); range(3) = 1 the Newton systems solved through
// the half-size Schur complement (second_order_lu.hpp), 0 the whole LU;
// range(4) at most so many steps between Jacobians (51: CVODE's default,
// used before the Schur complement).
void BM_BeamDampedBdfJacobian(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  Beam beam(n, "bdf");
  beam.command("par eta: 1e-" + std::to_string(st.range(1)));
  const interp::Model& m = *beam.session.model();
  interp::SolverSettings s;
  s.method = interp::Method::Bdf;
  s.rtol = s.atol = 1e-8;
  s.problem_jacobian = st.range(2) != 0;
  s.second_order_newton = st.range(3) != 0;
  s.jacobian_max_steps = st.range(4);
  interp::Simulator sim(m, s);
  interp::RunRequest req{.t0 = 0, .t1 = 1, .dt = 0.001};
  long steps = 0, evals = 0, jacobians = 0;
  std::string how;
  for (auto _ : st) {
    interp::RunState state;
    const interp::Results r = sim.run(state, beam.session.parameters(), {}, req, {});
    if (r.failure) {
      std::cerr << r.failure->message << '\n';
      std::abort();
    }
    steps += r.stats.steps;
    evals += r.rhs_calls;
    jacobians += r.stats.jacobian_evals;
    how = r.stats.jacobian;
  }
  const double runs = static_cast<double>(st.iterations());
  st.counters["steps_per_s"] = static_cast<double>(steps) / runs;
  st.counters["rhs_per_s"] = static_cast<double>(evals) / runs;
  st.counters["jacobians_per_s"] = static_cast<double>(jacobians) / runs;
  st.SetLabel(how);
}
BENCHMARK(BM_BeamDampedBdfJacobian)
    ->Args({16, 4, 1, 0, 51})
    ->Args({16, 4, 1, 1, 51})
    ->Args({16, 4, 1, 1, 200})
    ->Args({64, 4, 0, 0, 51})
    ->Args({64, 4, 1, 0, 51})
    ->Args({64, 4, 1, 0, 200})
    ->Args({64, 4, 1, 1, 51})
    ->Args({64, 4, 1, 1, 200})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

BENCHMARK(BM_BeamDampedBdf)
    ->Args({16, 5})
    ->Args({64, 4})
    ->Args({64, 5})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

// `beam_bench --count CASE RUNS [PARTS]`: RUNS simulated seconds of the
// PARTS-part beam (64) with eta = 1e-4 s under bdf, with CVODE's difference
// quotients (dq) or the model's Jacobian (ad), with the defaults (the
// Newton systems through the Schur complement, at most 200 steps between
// Jacobians), or as before them (-whole: the whole LU, CVODE's 51 steps),
// or with the Schur complement and 51 steps (-51), and nothing else, for
// callgrind's instruction counts.
int count(const std::string& which, int runs, int parts) {
  if (which != "dq" && which != "ad" && which != "dq-whole" && which != "ad-whole" &&
      which != "ad-51")
    return 2;
  Beam beam(parts, "bdf");
  beam.command("par eta: 1e-4");
  interp::SolverSettings s;
  s.method = interp::Method::Bdf;
  s.rtol = s.atol = 1e-8;
  s.problem_jacobian = which.starts_with("ad");
  s.second_order_newton = !which.ends_with("-whole");
  if (which.ends_with("-whole") || which.ends_with("-51")) s.jacobian_max_steps = 51;
  interp::Simulator sim(*beam.session.model(), s);
  const interp::RunRequest req{.t0 = 0, .t1 = 1, .dt = 0.001};
  CALLGRIND_TOGGLE_COLLECT;
  for (int r = 0; r < runs; ++r) {
    interp::RunState state;
    const interp::Results res = sim.run(state, beam.session.parameters(), {}, req, {});
    benchmark::DoNotOptimize(res.rows());
  }
  CALLGRIND_TOGGLE_COLLECT;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if ((argc == 4 || argc == 5) && std::string(argv[1]) == "--count")
    return count(argv[2], std::atoi(argv[3]), argc == 5 ? std::atoi(argv[4]) : 64);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
