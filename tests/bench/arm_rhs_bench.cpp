// What one right-hand side of the `arm` block costs, against baselines in
// the same run:
//   - at n = 3, `syst arm` (the thesis arm by Newton-Euler and the
//     articulated-body algorithm) against the parsed closed form of the
//     same arm (the thesis listings ThreeLinkSys, MQValue, ConnectingSys);
//   - at n = 128 (a random chain), `syst arm(TABLE,mq)` against
//     `syst arm(TABLE)`: the auxiliaries M and Q are computed at store
//     points only, so the right-hand side should cost the same.
// Both through the model's right-hand-side tape (ModelOde::rhs), as a
// solver calls it. Google Benchmark times them and prints the ratios;
// `arm_rhs_bench --count CASE CALLS` instead makes CALLS evaluations of one
// case with callgrind collecting only around them (run it under
// `valgrind --tool=callgrind --collect-atstart=no`; rhs_instructions.sh
// does, and prints instructions per call and the ratios).
#include <benchmark/benchmark.h>

#include <valgrind/callgrind.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "blocks/arm/dh_table.hpp"
#include "blocks/registry.hpp"
#include "interpreter/compile/model.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/session/session.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace {

using namespace clyde;
namespace fs = std::filesystem;

// A loaded model, its run state prepared, and a state vector to evaluate at.
struct Case {
  std::ostringstream out, err;
  interp::Session session{out, err};
  interp::RunState state;
  std::vector<double> y, ydot;
  fs::path table;

  void command(const std::string& line) {
    if (!session.run_line(line, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
  void prepare() {
    const interp::Model& m = *session.model();
    interp::prepare_run(m, state, session.parameters(), session.initial_values(), 0);
    y.assign(m.state_slots().size(), 0);
    ydot.assign(y.size(), 0);
  }
  ~Case() {
    std::error_code ec;
    if (!table.empty()) fs::remove(table, ec);
  }
};

// The same pose and rates for both three-link forms (names differ).
const std::map<std::string, double> kThreeLinkState = {
    {"theta1", 0.3}, {"theta2", -0.7}, {"theta3", 0.4},
    {"thetadot1", 0.1}, {"thetadot2", -0.2}, {"thetadot3", 0.5},
    {"q1", 0.3}, {"q2", -0.7}, {"q3", 0.4},
    {"qd1", 0.1}, {"qd2", -0.2}, {"qd3", 0.5}};

void three_link_state(Case& c) {
  const interp::Model& m = *c.session.model();
  for (size_t i = 0; i < c.y.size(); ++i) {
    const std::string& name = m.variables()[m.state_variables()[i]].key;
    auto it = kThreeLinkState.find(name);
    if (it == kThreeLinkState.end()) {
      std::cerr << "no bench value for state " << name << '\n';
      std::abort();
    }
    c.y[i] = it->second;
  }
}

std::unique_ptr<Case> parsed_three_link() {
  auto c = std::make_unique<Case>();
  setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  c->command("thesis_arm 0.5");
  c->prepare();
  three_link_state(*c);
  return c;
}

std::unique_ptr<Case> arm_three_link() {
  auto c = std::make_unique<Case>();
  c->command("syst arm");
  c->prepare();
  three_link_state(*c);
  return c;
}

// A random n-link chain (the model-size benchmark's seed), with or without mq.
std::unique_ptr<Case> arm_random(int n, bool mq) {
  auto c = std::make_unique<Case>();
  std::mt19937_64 rng(4321);
  const blocks::arm::Chain chain = blocks::arm::test::random_chain(n, rng);
  c->table = fs::temp_directory_path() / ("clyde_arm_rhs_" + std::to_string(getpid()) + "_" +
                                          std::to_string(n) + (mq ? "_mq" : "") + ".dh");
  {
    std::ofstream f(c->table);
    f << blocks::arm::write_dh_table(chain);
  }
  c->command("syst arm(" + c->table.string() + (mq ? ",mq)" : ")"));
  c->prepare();
  // States in the model's order: q1 qd1 q2 qd2 ... (the block declares them so).
  const blocks::arm::test::RandomState s = blocks::arm::test::random_state(chain, rng);
  const interp::Model& m = *c->session.model();
  for (size_t i = 0; i < c->y.size(); ++i) {
    const std::string& key = m.variables()[m.state_variables()[i]].key;
    const bool rate = key.rfind("qd", 0) == 0;
    const int joint = std::stoi(key.substr(rate ? 2 : 1)) - 1;
    c->y[i] = rate ? s.qd(joint) : s.q(joint);
  }
  return c;
}

// The cases by name, made once.
Case& get(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Case>> cases;
  auto& c = cases[name];
  if (c) return *c;
  if (name == "parsed3") c = parsed_three_link();
  else if (name == "arm3") c = arm_three_link();
  else if (name == "arm128") c = arm_random(128, false);
  else if (name == "arm128mq") c = arm_random(128, true);
  else {
    std::cerr << "unknown case '" << name << "' (parsed3, arm3, arm128, arm128mq)\n";
    std::exit(2);
  }
  return *c;
}

void rhs_loop(benchmark::State& st, const char* name) {
  Case& c = get(name);
  interp::ModelOde ode(*c.session.model(), c.state);
  for (auto _ : st) {
    ode.rhs(0.0, c.y.data(), c.ydot.data());
    benchmark::DoNotOptimize(c.ydot.data());
  }
}

void BM_RhsParsed3(benchmark::State& st) { rhs_loop(st, "parsed3"); }
void BM_RhsArm3(benchmark::State& st) { rhs_loop(st, "arm3"); }
void BM_RhsArm128(benchmark::State& st) { rhs_loop(st, "arm128"); }
void BM_RhsArm128Mq(benchmark::State& st) { rhs_loop(st, "arm128mq"); }
BENCHMARK(BM_RhsParsed3);
BENCHMARK(BM_RhsArm3);
BENCHMARK(BM_RhsArm128);
BENCHMARK(BM_RhsArm128Mq);

// CALLS right-hand sides of one case, callgrind collecting only those.
int count(const std::string& name, long calls) {
  Case& c = get(name);
  interp::ModelOde ode(*c.session.model(), c.state);
  ode.rhs(0.0, c.y.data(), c.ydot.data());  // warm: first-touch costs stay out
  CALLGRIND_TOGGLE_COLLECT;
  for (long k = 0; k < calls; ++k) ode.rhs(0.0, c.y.data(), c.ydot.data());
  CALLGRIND_TOGGLE_COLLECT;
  std::cout << name << ": " << calls << " right-hand sides, d/dt of the first state "
            << c.ydot[0] << '\n';
  return 0;
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) times[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;
};

}  // namespace

int main(int argc, char** argv) {
  blocks::register_all();
  if (argc == 4 && std::string(argv[1]) == "--count") return count(argv[2], std::atol(argv[3]));
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto ratio = [&](const char* a, const char* b, const char* what) {
    if (reporter.times.count(a) && reporter.times.count(b))
      std::cout << what << ": " << a << " / " << b << " = " << reporter.times[a] / reporter.times[b]
                << '\n';
  };
  ratio("BM_RhsArm3", "BM_RhsParsed3", "arm block against the parsed closed form, n = 3");
  ratio("BM_RhsArm128Mq", "BM_RhsArm128", "arm with mq against without, n = 128");
  benchmark::Shutdown();
}
