// Generation time and expression size of dyngen's derivations (issue 12):
// Newton-Euler against Lagrange-Euler on the same arms, 2 to 6 links, every
// entry of the table a name (twists alternating pi/2 and 0, the last joint
// prismatic from three links on). Counters: ops, the operation count of
// all entries of M and Q in the multiple-angle form as written.
#include <benchmark/benchmark.h>

#include <sstream>

#include "blocks/arm/symbolic/derive.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "blocks/arm/symbolic/trig_form.hpp"

namespace {

using namespace clyde::blocks::arm::symbolic;

std::string table(int n) {
  std::ostringstream t;
  t << "gravity 0 0 -g\n";
  for (int i = 1; i <= n; ++i) {
    const std::string k = std::to_string(i);
    const bool p = n >= 3 && i == n;
    t << (p ? "P " : "R ") << "a" << k << ' ' << (i % 2 ? "pi/2" : "0") << ' ' << (p ? "0" : "d" + k)
      << " 0 m" << k << " cx" << k << " cy" << k << " 0 Ix" << k << " Iy" << k << " Iz" << k << '\n';
  }
  return t.str();
}

void generate(benchmark::State& state, Method method) {
  const int n = static_cast<int>(state.range(0));
  const SymChain chain = parse_sym_table(table(n), "bench").chain;
  int ops = 0;
  for (auto _ : state) {
    const Dynamics d = derive(chain, method);
    ops = 0;
    for (const GiNaC::ex& e : d.m) ops += operation_count(format(compact(e, n), Style::Clyde));
    for (const GiNaC::ex& e : d.q) ops += operation_count(format(compact(e, n), Style::Clyde));
  }
  state.counters["ops"] = ops;
}

void NewtonEuler(benchmark::State& s) { generate(s, Method::NewtonEuler); }
void LagrangeEuler(benchmark::State& s) { generate(s, Method::LagrangeEuler); }

BENCHMARK(NewtonEuler)->DenseRange(2, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(LagrangeEuler)->DenseRange(2, 6)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
