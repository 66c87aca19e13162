// Sweeps (Session::sweep on the run room's thread pool): 1000 runs of the
// thesis three-link arm (ThreeLinkSys, MQValue, ConnectingSys; m2 from 1 to
// 2, 0.2 s each) on one thread and on two, and the per-run cost of a sweep
// beyond the simulations themselves: a trivial model swept on one thread
// against the same runs made by a bare loop of Simulator::run. Prints the
// speed-up and the overhead a run at the end.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "interpreter/run/simulator.hpp"
#include "interpreter/session/session.hpp"
#include "interpreter/session/sweep.hpp"

namespace {

using namespace clyde;

struct Loaded {
  std::ostringstream out, err;
  interp::Session session{out, err};
  explicit Loaded(const std::string& commands) {
    setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
    if (!session.run_commands(std::make_shared<const Source>("bench", commands), false)) {
      std::cerr << err.str();
      std::abort();
    }
  }
  int var(const std::string& key) const { return session.model()->find_variables(key)[0]; }
  // `points` values of `swept` from 1 to 2.
  interp::SweepRequest request(const std::string& swept, const std::string& output, size_t points,
                               double t1) const {
    interp::SweepRequest r;
    r.variables = {var(swept)};
    for (size_t k = 0; k < points; ++k)
      r.points.push_back({1 + static_cast<double>(k) / static_cast<double>(points - 1)});
    r.run.t1 = t1;
    r.outputs = {var(output)};
    return r;
  }
};

Loaded& arm() {
  static Loaded a("syst ThreeLinkSys MQValue ConnectingSys\ninit theta2: -1.5\nerror 1e-8");
  return a;
}

constexpr size_t kArmRuns = 1000;
constexpr size_t kTrivialRuns = 20000;

void BM_ArmSweep(benchmark::State& st) {
  interp::SweepRequest r = arm().request("m2", "theta2", kArmRuns, 0.2);
  r.jobs = static_cast<unsigned>(st.range(0));
  for (auto _ : st) {
    interp::SweepOutcome o = arm().session.sweep(r);
    if (o.finished != kArmRuns || !o.failures.empty()) std::abort();
  }
  st.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(kArmRuns) * static_cast<double>(st.iterations()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ArmSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One clone of the parsed arm's model (a sweep makes one a thread).
void BM_ArmClone(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(arm().session.model()->clone());
}
BENCHMARK(BM_ArmClone)->Unit(benchmark::kMicrosecond);

// A decay over [0, 1] stored at its two ends: a few steps, so that what a
// sweep adds to each run shows.
struct Decay {
  std::ostringstream out, err;
  interp::Session session{out, err};
  Decay() {
    const std::string dir = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
    const std::string file = dir + "/clyde_sweep_bench_decay.t";
    std::ofstream(file) << "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\ndx = -k*x\nk: 1\nx: 1\nEND\n";
    if (!session.run_line("syst " + file, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
  int var(const std::string& key) const { return session.model()->find_variables(key)[0]; }
};

Decay& decay() {
  static Decay d;
  return d;
}

interp::SweepRequest decay_request() {
  interp::SweepRequest r;
  r.variables = {decay().var("k")};
  for (size_t k = 0; k < kTrivialRuns; ++k)
    r.points.push_back({1 + static_cast<double>(k) / static_cast<double>(kTrivialRuns)});
  r.run.t1 = 1;
  r.run.dt = 0.5;
  r.outputs = {decay().var("x")};
  r.jobs = 1;
  return r;
}

// The sweep: clones, threads, each point's settings, each run's summary
// and the table.
void BM_TrivialSweep(benchmark::State& st) {
  const interp::SweepRequest r = decay_request();
  for (auto _ : st) benchmark::DoNotOptimize(decay().session.sweep(r));
}
BENCHMARK(BM_TrivialSweep)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same runs alone: one Simulator, one run state, the same settings.
void BM_TrivialRuns(benchmark::State& st) {
  const interp::SweepRequest r = decay_request();
  const interp::Model& m = *decay().session.model();
  interp::Simulator sim(m, decay().session.settings());
  interp::RunState state;
  interp::Overrides parameters;
  const std::vector<int> store = r.outputs;
  for (auto _ : st)
    for (const std::vector<double>& point : r.points) {
      parameters[r.variables[0]] = point[0];
      benchmark::DoNotOptimize(sim.run(state, parameters, {}, r.run, store));
    }
}
BENCHMARK(BM_TrivialRuns)->Unit(benchmark::kMillisecond)->UseRealTime();

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) times[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;  // ms
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto& t = reporter.times;
  if (t.count("BM_ArmSweep/1/real_time") && t.count("BM_ArmSweep/2/real_time"))
    std::cout << "arm sweep of " << kArmRuns << " runs, 2 threads against 1: "
              << t["BM_ArmSweep/1/real_time"] / t["BM_ArmSweep/2/real_time"] << " times faster\n";
  if (t.count("BM_TrivialSweep/real_time") && t.count("BM_TrivialRuns/real_time"))
    std::cout << "sweep overhead a run: "
              << (t["BM_TrivialSweep/real_time"] - t["BM_TrivialRuns/real_time"]) * 1e3 /
                     static_cast<double>(kTrivialRuns)
              << " us (runs alone " << t["BM_TrivialRuns/real_time"] * 1e3 / static_cast<double>(kTrivialRuns)
              << " us each)\n";
}
