// `linearize` of the 64-part spring beam (issue 10: under 50 ms), as
// `springbeam(64)` (clamped, 128 states) and `beam_springs(64)` (on a hub,
// 130 states), measured against a baseline in the same run: a one-sided
// difference-quotient Jacobian of the same model, one right-hand side per
// state plus one (what CVODE's own difference Jacobian costs).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/session/linear_analysis.hpp"
#include "interpreter/session/session.hpp"

namespace {

using namespace clyde;

struct Loaded {
  std::ostringstream out, err;
  interp::Session session{out, err};
  explicit Loaded(const std::string& block) {
    blocks::register_all();
    command("syst " + block);
  }
  void command(const std::string& line) {
    if (!session.run_line(line, "bench", 1)) {
      std::cerr << err.str();
      std::abort();
    }
  }
};

const char* const kBlocks[] = {"springbeam(64)", "beam_springs(64)"};

// The whole command: the operating point, the Jacobians by automatic
// differentiation of the tapes and the block's own, the matrices kept.
void BM_Linearize(benchmark::State& st) {
  Loaded m(kBlocks[st.range(0)]);
  st.SetLabel(kBlocks[st.range(0)]);
  for (auto _ : st) m.command("linearize");
  st.counters["states"] = static_cast<double>(m.session.linear()->linear.order());
}
BENCHMARK(BM_Linearize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The baseline: n + 1 right-hand sides, each state stepped in turn.
void BM_DifferenceJacobian(benchmark::State& st) {
  Loaded m(kBlocks[st.range(0)]);
  st.SetLabel(kBlocks[st.range(0)]);
  const interp::Model& model = *m.session.model();
  interp::RunState state;
  if (std::string e = interp::prepare_run(model, state, {}, {}, 0); !e.empty()) {
    std::cerr << e << '\n';
    std::abort();
  }
  interp::ModelOde ode(model, state);
  const size_t n = model.io().states.size();
  std::vector<double> y(n, 0.0), f0(n), f(n), J(n * n);
  for (auto _ : st) {
    ode.rhs(0.0, y.data(), f0.data());
    for (size_t j = 0; j < n; ++j) {
      const double h = 1.5e-8;
      y[j] += h;
      ode.rhs(0.0, y.data(), f.data());
      y[j] -= h;
      for (size_t i = 0; i < n; ++i) J[i * n + j] = (f[i] - f0[i]) / h;
    }
    benchmark::DoNotOptimize(J.data());
  }
  st.counters["states"] = static_cast<double>(n);
}
BENCHMARK(BM_DifferenceJacobian)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
