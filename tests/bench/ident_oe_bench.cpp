// `ident oe`'s whole fit of the chapter 6 motor's five parameters
// (a0 a1 a2 f1 f2) on 8 s of 256 Hz data: dsc1 holding dcmotor at a square
// demand of +-2 rad (period 4 s) is simulated once, its drive exported, and
// each iteration fits the open-loop motor replaying that drive, started
// from the least-squares estimates, to the record with seeded white noise
// (sigma 0.01 rad) added: every trial simulation and the central-difference
// Jacobians included. The target: under 1 s. The counter gives the
// simulations a fit used (the time over it, one's cost); OE_BENCH_SHOW=1
// prints the fit.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "blocks/registry.hpp"
#include "interpreter/ident/identification.hpp"
#include "interpreter/session/session.hpp"

namespace {

using namespace clyde;

struct Fixture {
  std::ostringstream out, err;
  interp::Session s{out, err};
  int data_run = 0;
  std::filesystem::path dir;
  ~Fixture() { std::filesystem::remove_all(dir); }

  bool run(const std::string& text) { return s.run_commands(std::make_shared<const Source>("bench", text), false); }

  Fixture() {
    blocks::register_all();
    setenv("CLYDE_PLOT", "none", 1);
    // In a directory of its own: the systems and the drive are files.
    dir = std::filesystem::temp_directory_path() / ("clyde-oe-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::current_path(dir);
    std::ofstream("servo.t") << "CONNECTING SYSTEM servo\nw[c] = y[sq]\ny[c] = y[m]\nu[m] = u[c]\nEND\n";
    std::ofstream("replay.t") << "CONNECTING SYSTEM replay\nu[m] = y[d]\nEND\n";
    if (!run("syst m=dcmotor c=dsc1 sq=square servo\npar amplitude[sq]: 2\npar period[sq]: 4\n"
             "store u[c] y[m]\nsimu 0 8 0.00390625\nexport drive.csv u[c]\n"))
      throw std::runtime_error(err.str());
    interp::Results noisy = *s.results();
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0, 0.01);
    const int y = noisy.column_of("y[m]");
    for (size_t k = 0; k < noisy.rows(); ++k) noisy.data[k * noisy.columns() + static_cast<size_t>(y)] += noise(rng);
    data_run = s.keep(std::move(noisy))->number;
    if (!run("ident ls dcmotor u[c] -> y[m] from " + std::to_string(data_run) +
             "\nsyst m=dcmotor d=table(drive.csv) replay\nstore y[m]\n"))
      throw std::runtime_error(err.str());
    ls = s.identification();
  }
  std::shared_ptr<const interp::Identification> ls;  // each fit's start
};

void BM_IdentOeMotor(benchmark::State& state) {
  static Fixture f;
  double simulations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    f.s.set_identification(f.ls);
    state.ResumeTiming();
    if (!f.run("ident oe a0 a1 a2 f1 f2 -> y[m] from " + std::to_string(f.data_run) + " start ls")) {
      state.SkipWithError(f.err.str().c_str());
      break;
    }
    const std::string text = f.out.str();
    const size_t at = text.rfind(" simulations;");
    simulations = std::stod(text.substr(text.rfind(", ", at) + 2));
    if (std::getenv("OE_BENCH_SHOW")) std::fprintf(stderr, "%s", text.c_str());
    f.out.str("");
  }
  state.counters["simulations"] = simulations;
}

BENCHMARK(BM_IdentOeMotor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
