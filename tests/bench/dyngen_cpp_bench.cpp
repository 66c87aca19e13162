// dyngen's generated C++ (tests/CMakeLists.txt writes it at build time from
// tests/blocks/arms/*.dh) against the arm block on the same arm: M and Q by
// the generated function against CRBA + RNEA (mass_matrix, bias), and the
// forward dynamics q'' = M^-1 (tau - Q) by the generated M, Q and a
// Cholesky solve against the articulated-body algorithm (forward_dynamics).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>
#include <string>
#include <vector>

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/symbolic/symbolic_table.hpp"
#include "tests/blocks/support/random_chain.hpp"

namespace clyde_dyngen {
void three_link(const double* q, const double* qd, double* m, double* Q);
void puma560(const double* q, const double* qd, double* m, double* Q);
}  // namespace clyde_dyngen

namespace {

using namespace clyde::blocks::arm;
using Generated = void (*)(const double*, const double*, double*, double*);

// The table as the arm block's chain; read by dyngen's reader, which (unlike
// the block's) accepts the PUMA 560's published inertias.
Chain chain_of(const std::string& arm) {
  const symbolic::SymTable t =
      symbolic::read_sym_table(std::string(CLYDE_SOURCE_DIR) + "/tests/blocks/arms/" + arm + ".dh");
  Chain c;
  for (const symbolic::SymLink& k : t.chain.links) {
    Link l;
    l.joint = k.prismatic ? Link::Joint::Prismatic : Link::Joint::Revolute;
    l.a = symbolic::to_double(k.a);
    l.alpha = symbolic::to_double(k.alpha);
    l.d = symbolic::to_double(k.d);
    l.theta = symbolic::to_double(k.theta);
    l.mass = symbolic::to_double(k.mass);
    for (int i = 0; i < 3; ++i) {
      l.com[i] = symbolic::to_double(k.com[static_cast<std::size_t>(i)]);
      for (int j = 0; j < 3; ++j)
        l.inertia(i, j) = symbolic::to_double(k.inertia[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
    }
    c.links.push_back(l);
  }
  for (int i = 0; i < 3; ++i) c.gravity[i] = symbolic::to_double(t.chain.gravity[static_cast<std::size_t>(i)]);
  return c;
}

struct Case {
  Chain chain;
  Workspace ws;
  clyde::blocks::arm::test::RandomState st;
  explicit Case(const std::string& arm) : chain(chain_of(arm)), ws(chain) {
    std::mt19937_64 rng(3);
    st = clyde::blocks::arm::test::random_state(chain, rng);
  }
};

void MQ_Generated(benchmark::State& state, const std::string& arm, Generated f) {
  Case c(arm);
  const int n = c.chain.joints();
  std::vector<double> m(static_cast<std::size_t>(n * n)), q(static_cast<std::size_t>(n));
  for (auto _ : state) {
    f(c.st.q.data(), c.st.qd.data(), m.data(), q.data());
    benchmark::DoNotOptimize(m.data());
    benchmark::DoNotOptimize(q.data());
  }
}

void MQ_CrbaRnea(benchmark::State& state, const std::string& arm) {
  Case c(arm);
  const int n = c.chain.joints();
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd q(n);
  for (auto _ : state) {
    mass_matrix(c.chain, c.ws, c.st.q, m);
    bias(c.chain, c.ws, c.st.q, c.st.qd, q);
    benchmark::DoNotOptimize(m.data());
    benchmark::DoNotOptimize(q.data());
  }
}

void Qdd_GeneratedCholesky(benchmark::State& state, const std::string& arm, Generated f) {
  Case c(arm);
  const int n = c.chain.joints();
  Eigen::MatrixXd m(n, n);  // symmetric: the row-major entries are its column-major ones
  Eigen::VectorXd q(n), qdd(n);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  for (auto _ : state) {
    f(c.st.q.data(), c.st.qd.data(), m.data(), q.data());
    llt.compute(m);
    qdd = llt.solve(c.st.tau - q);
    benchmark::DoNotOptimize(qdd.data());
  }
}

void Qdd_Aba(benchmark::State& state, const std::string& arm) {
  Case c(arm);
  Eigen::VectorXd qdd(c.chain.joints());
  for (auto _ : state) {
    forward_dynamics(c.chain, c.ws, c.st.q, c.st.qd, c.st.tau, qdd);
    benchmark::DoNotOptimize(qdd.data());
  }
}

BENCHMARK_CAPTURE(MQ_Generated, three_link, "three_link", &clyde_dyngen::three_link);
BENCHMARK_CAPTURE(MQ_CrbaRnea, three_link, "three_link");
BENCHMARK_CAPTURE(Qdd_GeneratedCholesky, three_link, "three_link", &clyde_dyngen::three_link);
BENCHMARK_CAPTURE(Qdd_Aba, three_link, "three_link");
BENCHMARK_CAPTURE(MQ_Generated, puma560, "puma560", &clyde_dyngen::puma560);
BENCHMARK_CAPTURE(MQ_CrbaRnea, puma560, "puma560");
BENCHMARK_CAPTURE(Qdd_GeneratedCholesky, puma560, "puma560", &clyde_dyngen::puma560);
BENCHMARK_CAPTURE(Qdd_Aba, puma560, "puma560");

}  // namespace

BENCHMARK_MAIN();
