// A Bode plot of a linearised model of order 200 (a parsed chain of 100
// masses and springs), 300 frequencies: the Hessenberg reduction once and an
// O(n^2) solve a frequency (what `bode` does), against the baseline of a
// fresh LU factorisation at every frequency; and the whole `bode` command,
// linearisation included, and `linearize` alone.
#include <benchmark/benchmark.h>

#include <complex>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Dense>

#include "interpreter/analysis/bode.hpp"
#include "interpreter/analysis/linearise.hpp"
#include "interpreter/session/session.hpp"

namespace {

using namespace clyde;

// x_i'' = k (x_{i-1} - 2 x_i + x_{i+1}) - c x_i', the first driven by F, the
// last free: 2 n states.
std::string chain(int n) {
  std::ostringstream s;
  s << "CONTINUOUS SYSTEM chain\nINPUT F\nOUTPUT x" << n << "\nSTATE";
  for (int i = 1; i <= n; ++i) s << " x" << i << " v" << i;
  s << "\nDER";
  for (int i = 1; i <= n; ++i) s << " dx" << i << " dv" << i;
  s << "\n";
  for (int i = 1; i <= n; ++i) {
    const std::string left = i == 1 ? "0" : "x" + std::to_string(i - 1);
    const std::string right = i == n ? "x" + std::to_string(i) : "x" + std::to_string(i + 1);
    s << "dx" << i << " = v" << i << "\n";
    s << "dv" << i << " = k*(" << left << " - 2*x" << i << " + " << right << ") - c*v" << i
      << (i == 1 ? " + F" : "") << "\n";
  }
  s << "F: 0\nk: 400\nc: 0.5\nEND\n";
  return s.str();
}

struct Chain {
  std::ostringstream out, err;
  interp::Session session{out, err};
  interp::LinearModel lm;
  Chain() {
    const std::string path = "/tmp/clyde_bode_bench_chain.t";
    std::ofstream(path) << chain(100);
    command("syst " + path);
    std::string why;
    const interp::Model& m = *session.model();
    auto made = interp::linearise(m, {}, {}, {m.io().inputs.front()}, m.io().outputs, why);
    if (!made) {
      std::cerr << why << '\n';
      std::abort();
    }
    lm = *made;
  }
  void command(const std::string& line) {
    if (!session.run_line(line, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
};

Chain& the_chain() {
  static Chain c;
  return c;
}

void BM_BodeHessenberg(benchmark::State& st) {
  const interp::StateSpace& ss = the_chain().lm.ss;
  const std::vector<double> w = interp::log_grid(0.1, 100, 300);
  for (auto _ : st) {
    benchmark::DoNotOptimize(interp::FrequencyResponse(ss).along(w));
  }
  st.counters["order"] = static_cast<double>(ss.A.rows());
}
BENCHMARK(BM_BodeHessenberg)->Unit(benchmark::kMillisecond);

// The baseline: (j w I - A) factorised afresh at each frequency.
void BM_BodeFreshLu(benchmark::State& st) {
  const interp::StateSpace& ss = the_chain().lm.ss;
  const std::vector<double> w = interp::log_grid(0.1, 100, 300);
  using cd = std::complex<double>;
  const Eigen::MatrixXcd A = ss.A.cast<cd>(), B = ss.B.cast<cd>(), C = ss.C.cast<cd>();
  for (auto _ : st) {
    for (double x : w) {
      Eigen::MatrixXcd K = -A;
      K.diagonal().array() += cd(0, x);
      benchmark::DoNotOptimize(Eigen::MatrixXcd(C * K.partialPivLu().solve(B)));
    }
  }
}
BENCHMARK(BM_BodeFreshLu)->Unit(benchmark::kMillisecond);

// `bode 0.1 100` at the prompt: linearisation (order 200, by the model's
// Jacobian), the 300 frequencies and the run kept.
void BM_BodeCommand(benchmark::State& st) {
  Chain& c = the_chain();
  int k = 0;
  for (auto _ : st) {
    // A changed parameter makes the command linearise again.
    c.command("par c: " + std::to_string(0.5 + 1e-3 * (++k % 2)));
    c.command("bode 0.1 100");
  }
}
BENCHMARK(BM_BodeCommand)->Unit(benchmark::kMillisecond);

void BM_Linearize(benchmark::State& st) {
  Chain& c = the_chain();
  for (auto _ : st) c.command("linearize");
}
BENCHMARK(BM_Linearize)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
