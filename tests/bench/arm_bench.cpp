// Forward dynamics of random n-link chains (n = 1, 2, 4, ..., 256): the O(n)
// articulated-body algorithm against the mass-matrix solve (CRBA + Cholesky),
// with recursive Newton-Euler for scale. Prints the fitted exponent of time
// against n (log-log least squares over n >= 8) for each.
#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <string>

#include <unistd.h>

#include "blocks/arm/dynamics.hpp"
#include "tests/bench/loglog_fit.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace {

using namespace clyde::blocks::arm;

struct Setup {
  Chain chain;
  Workspace ws;
  test::RandomState state;
  Eigen::VectorXd out;
  explicit Setup(int n, std::mt19937_64 rng = std::mt19937_64(1234))
      : chain(test::random_chain(n, rng)), ws(chain), state(test::random_state(chain, rng)),
        out(n) {}
};

Setup& setup(int n) {
  static std::map<int, std::unique_ptr<Setup>> cache;
  auto& s = cache[n];
  if (!s) s = std::make_unique<Setup>(n);
  return *s;
}

void BM_ForwardAba(benchmark::State& st) {
  Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forward_dynamics(s.chain, s.ws, s.state.q, s.state.qd, s.state.tau, s.out);
    benchmark::DoNotOptimize(s.out.data());
  }
}
BENCHMARK(BM_ForwardAba)->RangeMultiplier(2)->Range(1, 256);

void BM_ForwardCrba(benchmark::State& st) {
  Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forward_dynamics_crba(s.chain, s.ws, s.state.q, s.state.qd, s.state.tau, s.out);
    benchmark::DoNotOptimize(s.out.data());
  }
}
BENCHMARK(BM_ForwardCrba)->RangeMultiplier(2)->Range(1, 256);

void BM_InverseRnea(benchmark::State& st) {
  Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    inverse_dynamics(s.chain, s.ws, s.state.q, s.state.qd, s.state.qdd, s.out);
    benchmark::DoNotOptimize(s.out.data());
  }
}
BENCHMARK(BM_InverseRnea)->RangeMultiplier(2)->Range(1, 256);

// Collects (family, n) -> CPU time per call (steadier than wall time on a
// shared machine; the runs are single-threaded).
class FitReporter : public benchmark::ConsoleReporter {
 public:
  FitReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.benchmark_name();
      const auto slash = name.find('/');
      if (slash == std::string::npos) continue;
      times[name.substr(0, slash)][std::stoi(name.substr(slash + 1))] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::map<int, double>> times;
};

// Slope of log t against log n over n >= 8.
double exponent(const std::map<int, double>& t) {
  std::vector<std::pair<double, double>> points;
  for (const auto& [n, time] : t)
    if (n >= 8) points.emplace_back(n, time);
  return clyde::bench::loglog_slope(points);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  FitReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  for (const auto& [family, t] : reporter.times) {
    std::cout << family << ": time ~ n^" << exponent(t) << " (log-log fit, n >= 8)";
    if (t.size() >= 2) {
      const auto last = std::prev(t.end()), before = std::prev(last);
      std::cout << "; n^" << std::log(last->second / before->second) /
                                 std::log(static_cast<double>(last->first) / before->first)
                << " from n = " << before->first << " to " << last->first;
    }
    std::cout << "\n";
  }
  benchmark::Shutdown();
}
