// Benchmark: segment 1 (compute_component_modes) on the report's truck and on random
// damped non-symmetric components of NFREE = 10, 100, 400 and 1000 free coordinates (issue 6;
// a 2*NFREE dggev each), next to that bare dggev on a pencil of the same order, so the share
// of segment 1's own work (reduction to the free coordinates, normalisation) can be read off.
#include <benchmark/benchmark.h>

#include <random>

#include "../numeric/random_system.hpp"
#include "../numeric/tvs14.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/segments.hpp"

namespace {

using namespace dynalist;

void BM_Segment1Truck(benchmark::State& state) {
  const deck::Component truck = numeric::testing::truck();
  for (auto _ : state) {
    benchmark::DoNotOptimize(numeric::compute_component_modes(truck).value());
  }
}
BENCHMARK(BM_Segment1Truck);

void BM_Segment1Random(benchmark::State& state) {
  std::mt19937 rng(3);
  const int nfree = static_cast<int>(state.range(0));
  const auto c = numeric::testing::random_component(rng, 1.0, 2, 0, nfree);
  for (auto _ : state) {
    benchmark::DoNotOptimize(numeric::compute_component_modes(c.component).value());
  }
  state.SetLabel(std::to_string(2 * nfree) + " states");
}
BENCHMARK(BM_Segment1Random)->Arg(10)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
// 2000 states: about a minute per solve on the team's machine, so one iteration a repetition
// and three repetitions whatever --benchmark_repetitions says.
BENCHMARK(BM_Segment1Random)
    ->Arg(1000)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond);

// The floor: dggev with right vectors on a random 2 NFREE pencil (the same order as the
// component's state-space pencil; the eigenvalue distribution differs, QZ's cost hardly).
void BM_BareDggev(benchmark::State& state) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto n = static_cast<Eigen::Index>(2 * state.range(0));
  Eigen::MatrixXd a(n, n), b(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = n01(rng), b(i, j) = n01(rng);
  numeric::RealGeneralizedEigenSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.compute(a, b));
  state.SetLabel(std::to_string(n) + " states");
}
BENCHMARK(BM_BareDggev)->Arg(10)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareDggev)->Arg(1000)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
