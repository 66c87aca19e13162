// What a command costs as the model grows: `syst arm(FILE,mq)` over random
// n-link chains (n = 8, 32, 128; the mass matrix makes ~n^2 variables, 17.9k
// at n = 128). Per-run set-up (a `simu` of one tiny step, a few right-hand
// sides) and a plain `disp` of every variable should both grow linearly with
// the variable count; the report prints the fitted exponent against it and
// the program fails when either exceeds 1.5, which a lookup that is linear
// per variable (quadratic in all) would far exceed (~2).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include "blocks/arm/dh_table.hpp"
#include "blocks/registry.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/session/session.hpp"
#include "tests/bench/loglog_fit.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace {

using namespace clyde;
namespace fs = std::filesystem;

// A session holding `syst arm(TABLE,mq)` for a random n-link chain, its
// table in a temporary file.
struct ArmModel {
  std::ostringstream out, err;
  interp::Session session{out, err};
  fs::path table;

  explicit ArmModel(int n) {
    blocks::register_all();
    std::mt19937_64 rng(4321);
    table = fs::temp_directory_path() /
            ("clyde_model_size_" + std::to_string(getpid()) + "_" + std::to_string(n) + ".dh");
    {
      std::ofstream f(table);
      f << blocks::arm::write_dh_table(blocks::arm::test::random_chain(n, rng));
    }
    command("syst arm(" + table.string() + ",mq)");
  }
  ~ArmModel() {
    std::error_code ec;
    fs::remove(table, ec);
  }
  void command(const std::string& line) {
    if (!session.run_line(line, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
  size_t variables() const { return session.model()->variables().size(); }
};

ArmModel& arm(int n) {
  static std::map<int, std::unique_ptr<ArmModel>> cache;
  auto& a = cache[n];
  if (!a) a = std::make_unique<ArmModel>(n);
  return *a;
}

// One store interval over a microsecond: the cost is the run's set-up
// (names, slots, the start checks, two stored rows), not the integration.
void BM_SimuSetup(benchmark::State& st) {
  ArmModel& a = arm(static_cast<int>(st.range(0)));
  for (auto _ : st) a.command("simu 0 1e-6 1e-6");
  st.counters["variables"] = static_cast<double>(a.variables());
  st.counters["rhs_calls"] = static_cast<double>(a.session.results()->rhs_calls);
}
BENCHMARK(BM_SimuSetup)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);

// `disp`: the name and value of every variable.
void BM_Disp(benchmark::State& st) {
  ArmModel& a = arm(static_cast<int>(st.range(0)));
  a.command("simu 0 1e-6 1e-6");
  for (auto _ : st) {
    a.out.str("");
    a.command("disp");
  }
  st.counters["variables"] = static_cast<double>(a.variables());
}
BENCHMARK(BM_Disp)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);

// Collects (family, n) -> (variables, CPU time per iteration).
class GrowthReporter : public benchmark::ConsoleReporter {
 public:
  GrowthReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.benchmark_name();
      const auto slash = name.find('/');
      if (slash == std::string::npos) continue;
      auto it = r.counters.find("variables");
      if (it == r.counters.end()) continue;
      points[name.substr(0, slash)][std::stoi(name.substr(slash + 1))] = {it->second.value,
                                                                          r.GetAdjustedCPUTime()};
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::map<int, std::pair<double, double>>> points;
};

// Slope of log time against log variables (least squares).
double exponent(const std::map<int, std::pair<double, double>>& p) {
  std::vector<std::pair<double, double>> points;
  for (const auto& [n, vt] : p) points.push_back(vt);
  return clyde::bench::loglog_slope(points);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  GrowthReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  int status = 0;
  for (const auto& [family, p] : reporter.points) {
    const double e = exponent(p);
    std::cout << family << ": time ~ variables^" << e << " (log-log fit over n =";
    for (const auto& [n, vt] : p) std::cout << ' ' << n << " (" << vt.first << ")";
    std::cout << ")\n";
    if (e > 1.5) {
      std::cout << family << ": grows faster than linearly in the model's size\n";
      status = 1;
    }
  }
  benchmark::Shutdown();
  return status;
}
