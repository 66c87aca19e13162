// `ident ls dcmotor`'s numerics on N samples of the chapter 6 motor (256 Hz):
// the whole fit (four filter passes, the QR, the condition number and the
// Newey-West standard errors) against its baseline, Eigen's
// column-pivoting QR solve of the same N x 5 regression alone, measured in
// the same run. The target: 2048 samples in under 1 ms. Then the
// open-loop comparison that follows the fit: the motor simulated exactly
// over the same samples (a matrix exponential an interval, its stops and
// reversals located).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include "interpreter/ident/dcmotor_simulation.hpp"
#include "interpreter/ident/dcmotor_structure.hpp"
#include "interpreter/ident/least_squares.hpp"
#include "tests/interpreter/ident/motor_data.hpp"

namespace {

using namespace clyde;

interp::MotorData data(int n) { return test::smooth_motor(test::kThesisMotor, 1.0 / 256, n); }

void BM_IdentLeastSquares(benchmark::State& state) {
  const interp::MotorData d = data(static_cast<int>(state.range(0)));
  const interp::StateVariableFilter filter(20);
  for (auto _ : state) {
    const interp::Regression r = interp::dcmotor_regression(d, filter, {interp::Hold::Zero, interp::Hold::Linear},
                                                            std::vector<std::optional<double>>(5));
    std::string why;
    auto fit = interp::fit_least_squares(r, why);
    benchmark::DoNotOptimize(fit);
  }
}

void BM_QrSolveAlone(benchmark::State& state) {
  const interp::MotorData d = data(static_cast<int>(state.range(0)));
  const interp::Regression r = interp::dcmotor_regression(d, interp::StateVariableFilter(20),
                                                          {interp::Hold::Zero, interp::Hold::Linear},
                                                          std::vector<std::optional<double>>(5));
  for (auto _ : state) {
    Eigen::VectorXd theta = r.X.colPivHouseholderQr().solve(r.phi);
    benchmark::DoNotOptimize(theta);
  }
}

void BM_OpenLoopSimulation(benchmark::State& state) {
  const interp::MotorData d = data(static_cast<int>(state.range(0)));
  const interp::MotorParameters p{0.8, 3, 0.5, 26, 10};
  for (auto _ : state) {
    auto m = interp::simulate_dcmotor(p, d.t, d.u, interp::Hold::Zero, d.y[0], d.speed[0]);
    benchmark::DoNotOptimize(m);
  }
}

BENCHMARK(BM_IdentLeastSquares)->Arg(2048)->Arg(8192)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QrSolveAlone)->Arg(2048)->Arg(8192)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenLoopSimulation)->Arg(2048)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
