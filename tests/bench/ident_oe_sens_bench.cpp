// `ident oe`'s cost with the Jacobian from CVODES forward sensitivities
// against central differences of simulations, on continuous parsed models
// that qualify for both: a damped oscillator's k and c from its free
// response (2 parameters), and two masses on springs driven by a sine
// (k1 k2 c1 c2: 4 parameters), each on seeded noisy data (sigma 0.01) from
// the same start. The counters give the simulations and the sensitivity
// runs a fit used; the ratio of the times is the figure in docs/commands.md.
// OE_BENCH_SHOW=1 prints the fits.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "blocks/registry.hpp"
#include "interpreter/session/session.hpp"

namespace {

using namespace clyde;

struct Case {
  const char* file;
  const char* text;
  const char* start;  // par commands
  const char* fit;    // ident oe ... without the data run and the choice
};

const Case kCases[] = {
    {"osc.t",
     "CONTINUOUS SYSTEM osc\nSTATE x v\nDER dx dv\nOUTPUT y\ndx = v\ndv = -k*x - c*v\ny = x\n"
     "k: 4\nc: 0.5\nx: 1\nEND\n",
     "par k: 3\npar c: 0.9\n", "ident oe k c -> y"},
    {"two.t",
     "CONTINUOUS SYSTEM two\nSTATE x1 v1 x2 v2\nDER dx1 dv1 dx2 dv2\nOUTPUT y1 y2\nTIME t\n"
     "dx1 = v1\ndv1 = sin(1.3*t) - k1*x1 - c1*v1 + k2*(x2 - x1) + c2*(v2 - v1)\n"
     "dx2 = v2\ndv2 = -k2*(x2 - x1) - c2*(v2 - v1)\ny1 = x1\ny2 = x2\n"
     "k1: 3\nk2: 2\nc1: 0.3\nc2: 0.2\nEND\n",
     "par k1: 2.5\npar k2: 2.4\npar c1: 0.4\npar c2: 0.15\n", "ident oe k1 k2 c1 c2 -> y1 y2"},
};

struct Fixture {
  std::ostringstream out, err;
  interp::Session s{out, err};
  std::filesystem::path dir;
  interp::Results data[2];  // kept again before each fit: fits' runs push old runs out
  ~Fixture() { std::filesystem::remove_all(dir); }
  bool run(const std::string& text) { return s.run_commands(std::make_shared<const Source>("bench", text), false); }

  Fixture() {
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    dir = std::filesystem::temp_directory_path() / ("clyde-oe-sens-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::current_path(dir);
    for (const Case& c : kCases) std::ofstream(c.file) << c.text;
  }
  // Loads case `i` and its noisy data (once a case).
  void load(int i) {
    const Case& c = kCases[i];
    const std::string name = std::string(c.file).substr(0, std::string(c.file).size() - 2);
    if (!run("syst " + name + "\nerror 1e-6\n")) throw std::runtime_error(err.str());
    const bool two = i == 1;
    if (!run(std::string("store ") + (two ? "y1 y2" : "y") + "\nsimu 0 10 0.02\n")) throw std::runtime_error(err.str());
    interp::Results noisy = *s.results();
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 0.01);
    for (double& v : noisy.data) v += noise(rng);
    data[i] = std::move(noisy);
  }
};

// The number just before `what` in the report, or -1.
double number_before(const std::string& text, const std::string& what) {
  const size_t at = text.find(what);
  if (at == std::string::npos) return -1;
  const size_t from = text.find_last_not_of("0123456789", at - 1) + 1;
  return std::stod(text.substr(from, at - from));
}

Fixture& fixture() {
  static Fixture f;
  return f;
}

// range(0): the case; range(1): 1 sensitivities, 0 differences.
void BM_IdentOeJacobian(benchmark::State& state) {
  Fixture& f = fixture();
  const int i = static_cast<int>(state.range(0));
  const bool sens = state.range(1) != 0;
  f.load(i);
  const Case& c = kCases[i];
  const std::string choice = sens ? " jacobian sens" : " jacobian diff";
  double simulations = 0, sensitivity_runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    f.out.str("");
    const int data_run = f.s.keep(interp::Results(f.data[i]))->number;
    const std::string fit = std::string(c.fit) + " from " + std::to_string(data_run) + choice;
    if (!f.run(c.start)) {
      state.SkipWithError(f.err.str().c_str());
      break;
    }
    state.ResumeTiming();
    if (!f.run(fit)) {
      state.SkipWithError(f.err.str().c_str());
      break;
    }
    const std::string text = f.out.str();
    simulations = number_before(text, " simulations");
    sensitivity_runs = std::max(0.0, number_before(text, " with sensitivities"));
    if (std::getenv("OE_BENCH_SHOW")) std::fprintf(stderr, "%s", text.c_str());
  }
  state.counters["simulations"] = simulations;
  state.counters["sensitivity_runs"] = sensitivity_runs;
  state.SetLabel(std::string(i == 0 ? "oscillator k c" : "two masses k1 k2 c1 c2") +
                 (sens ? ", sensitivities" : ", differences"));
}

BENCHMARK(BM_IdentOeJacobian)->ArgsProduct({{0, 1}, {1, 0}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
