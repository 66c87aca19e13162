// Generation time and expression size of `dyngen ritz N` (thesis section
// 4.4's Ritz-Kantorovitch link, blocks/arm/symbolic/ritz_derive.hpp), n = 2
// to 8 coordinates: the derivation (energies, Lagrange's equations and the
// Christoffel H) alone, and with every entry of D, H and C written in the
// compact form as `dyngen ritz N` prints it. Counter ops: the operation count
// of the written D, H and C.
#include <benchmark/benchmark.h>

#include "blocks/arm/symbolic/ritz_derive.hpp"
#include "blocks/arm/symbolic/trig_form.hpp"

namespace {

using namespace clyde::blocks::arm::symbolic;

void Derive(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(derive_ritz(n));
}

void DeriveAndWrite(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  int ops = 0;
  for (auto _ : state) {
    const RitzDynamics r = derive_ritz(n);
    ops = 0;
    for (const auto* part : {&r.d, &r.h, &r.c})
      for (const GiNaC::ex& e : *part) ops += operation_count(format(compact(e, n), Style::Clyde));
  }
  state.counters["ops"] = ops;
}

BENCHMARK(Derive)->DenseRange(2, 8)->Unit(benchmark::kMillisecond);
BENCHMARK(DeriveAndWrite)->DenseRange(2, 8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
