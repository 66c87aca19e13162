// The exact beam's linear analysis (blocks/beam): a 300-point Bode of G
// (evaluations at s = j omega, log grid 1 to 1e5 rad/s), and the first 20
// poles and zeros found by root-finding; the issue asks under 5 ms each.
// The baseline, measured in the same run, is the same Bode of the 20-mode
// modal expansion by a fresh complex LU a frequency (what a generic
// linear-model Bode would do with it).
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "blocks/beam/exact_analysis.hpp"

namespace {

using namespace clyde::blocks::beam;
using C = std::complex<double>;

// The experimental beam of section 4.6, with a hub and a tip mass.
const BeamParameters kBeam{.EI = 842.285, .rho = 2.45, .L = 0.727, .I0 = 0.02, .m = 0.15};

ExactAnalysis analysis() {
  ExactAnalysis a(0, {1, 2, 3});
  a.set(kBeam);
  return a;
}

void BM_BodeExact300(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < 300; ++i) {
      const double w = std::pow(10.0, 5.0 * i / 299);
      sum += std::abs(a.response(2, 0, C(0, w)));
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_BodeExact300)->Unit(benchmark::kMillisecond);

void BM_BodeModal20Baseline(benchmark::State& state) {
  const clyde::interp::StateSpace ss = analysis().modal_realisation(20);
  const Eigen::MatrixXcd A = ss.A.cast<C>(), B = ss.B.cast<C>(), Cm = ss.C.row(2).cast<C>();
  const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(A.rows(), A.rows());
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < 300; ++i) {
      const double w = std::pow(10.0, 5.0 * i / 299);
      sum += std::abs((Cm * (C(0, w) * I - A).partialPivLu().solve(B))(0, 0));
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_BodeModal20Baseline)->Unit(benchmark::kMillisecond);

void BM_Poles20(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) benchmark::DoNotOptimize(a.poles(20));
}
BENCHMARK(BM_Poles20)->Unit(benchmark::kMillisecond);

// Zeros of the tip angle (G: real ones) and of the hub angle (G1: on the
// imaginary axis), 20 each.
void BM_ZerosG20(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) benchmark::DoNotOptimize(a.zeros(2, 0, 20));
}
BENCHMARK(BM_ZerosG20)->Unit(benchmark::kMillisecond);

void BM_ZerosG1_20(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) benchmark::DoNotOptimize(a.zeros(0, 0, 20));
}
BENCHMARK(BM_ZerosG1_20)->Unit(benchmark::kMillisecond);

// The beam forced at its tip: the deflection's zeros include the off-axis
// ones, found by the argument principle on cells of the quadrant.
void BM_ZerosForcedDeflection20(benchmark::State& state) {
  ExactAnalysis a(0, {1, 2, 3});
  BeamParameters forced = kBeam;
  forced.a = forced.L;
  a.set(forced);
  for (auto _ : state) benchmark::DoNotOptimize(a.zeros(1, 0, 20));
}
BENCHMARK(BM_ZerosForcedDeflection20)->Unit(benchmark::kMillisecond);

void BM_PolesAndZeros20(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.poles(20));
    benchmark::DoNotOptimize(a.zeros(2, 0, 20));
  }
}
BENCHMARK(BM_PolesAndZeros20)->Unit(benchmark::kMillisecond);

void BM_ModalRealisation20(benchmark::State& state) {
  const ExactAnalysis a = analysis();
  for (auto _ : state) benchmark::DoNotOptimize(a.modal_realisation(20));
}
BENCHMARK(BM_ModalRealisation20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
