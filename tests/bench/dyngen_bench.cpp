// Generation time and expression size of dyngen's derivations (issue 12):
// Newton-Euler against Lagrange-Euler on the same arms, 2 to 6 links, every
// entry of the table a name (twists alternating pi/2 and 0, the last joint
// prismatic from three links on), and the PUMA 560 of
// tests/blocks/arms/puma560.dh (numbers). Counters: ops, the operation
// count of all entries of M and Q in the multiple-angle form as written.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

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

void generate(benchmark::State& state, const SymChain& chain, Method method) {
  const int n = chain.joints();
  int ops = 0;
  for (auto _ : state) {
    const Dynamics d = derive(chain, method);
    ops = 0;
    for (const GiNaC::ex& e : d.m) ops += operation_count(format(compact(e, n), Style::Clyde));
    for (const GiNaC::ex& e : d.q) ops += operation_count(format(compact(e, n), Style::Clyde));
  }
  state.counters["ops"] = ops;
}

SymChain named(int n) { return parse_sym_table(table(n), "bench").chain; }
SymChain puma() {
  return read_sym_table(std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/puma560.dh").chain;
}

void NewtonEuler(benchmark::State& s) { generate(s, named(static_cast<int>(s.range(0))), Method::NewtonEuler); }
void LagrangeEuler(benchmark::State& s) {
  generate(s, named(static_cast<int>(s.range(0))), Method::LagrangeEuler);
}
// The derivation alone (expanded polynomials in c_i, s_i, no multiple-angle
// form, no text): what tests/sympy/dyngen_against_sympy.py also sets
// against SymPy's unsimplified Kane equations.
void NewtonEulerDeriveOnly(benchmark::State& s) {
  const SymChain chain = named(static_cast<int>(s.range(0)));
  for (auto _ : s) benchmark::DoNotOptimize(derive(chain, Method::NewtonEuler));
}
void Puma560NewtonEuler(benchmark::State& s) { generate(s, puma(), Method::NewtonEuler); }
void Puma560LagrangeEuler(benchmark::State& s) { generate(s, puma(), Method::LagrangeEuler); }

BENCHMARK(NewtonEuler)->DenseRange(2, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(LagrangeEuler)->DenseRange(2, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(NewtonEulerDeriveOnly)->DenseRange(2, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(Puma560NewtonEuler)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(Puma560LagrangeEuler)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
