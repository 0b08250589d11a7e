// The hunting sweep of the TVS car: 1000 speeds (50 to 1548.5 ft/s), every truck mode kept,
// each speed segment 1 (truck modes) + segment 2 + segment 3 (synthesis with eigenvectors).
// tools/bench-hunt-numpy.py does the same work with numpy/scipy for comparison.
#include <benchmark/benchmark.h>

#include "hunt/continued_solver.hpp"
#include "hunt/hunt.hpp"
#include "hunt/sweep.hpp"
#include "hunt/vehicle.hpp"

namespace {

using namespace dynalist::hunt;

const std::vector<double>& speeds() {
  static const std::vector<double> v = speed_grid(50.0, 50.0 + 999 * 1.5, 1.5);
  return v;
}

// The sweep alone (what the numpy script times), on 1 or 2 threads, with the default
// continuation (BM_HuntSweep1000) and with QZ at every speed (BM_HuntSweep1000Qz, the 1974
// procedure): the qz_starts (fresh starts: dgeev seeds, QZ where those fail) and newton
// counters say how much work the continuation still did from scratch.
void sweep(benchmark::State& state, SweepSolver solver) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const int threads = static_cast<int>(state.range(0));
  SweepStats stats;
  for (auto _ : state) {
    auto r = run_sweep(model, speeds(), threads, {}, solver, &stats);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["speeds_per_s"] = benchmark::Counter(
      static_cast<double>(speeds().size()), benchmark::Counter::kIsIterationInvariantRate);
  if (solver == SweepSolver::continuation) {
    state.counters["qz_starts"] = stats.qz_starts;
    state.counters["newton"] = stats.newton_iterations;
  }
}
void BM_HuntSweep1000(benchmark::State& state) {
  sweep(state, SweepSolver::continuation);
}
void BM_HuntSweep1000Qz(benchmark::State& state) {
  sweep(state, SweepSolver::qz);
}
BENCHMARK(BM_HuntSweep1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HuntSweep1000Qz)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One speed continued from the one before (the high-speed part of the grid, no QZ).
void BM_HuntContinuedSpeed(benchmark::State& state) {
  const VehicleModel model(tvs14_vehicle(), -1);
  ContinuedSolver solver(model);
  double v = 500.0;
  solver.solve(v);
  for (auto _ : state) {
    v = v >= 1400.0 ? 500.0 : v + 1.5;
    if (v == 500.0) solver.restart();
    auto m = solver.solve(v);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_HuntContinuedSpeed)->Unit(benchmark::kMicrosecond);

// The whole analysis: sweep, tracking, labels and the TOMS 748 refinement of every crossing.
void BM_HuntAnalysis1000(benchmark::State& state) {
  const VehicleModel model(tvs14_vehicle(), -1);
  for (auto _ : state) {
    auto r = analyze(model, speeds(), 2);
    benchmark::DoNotOptimize(r.crossings.data());
  }
}
BENCHMARK(BM_HuntAnalysis1000)->Unit(benchmark::kMillisecond)->UseRealTime();

// One speed by QZ (segments 1-3), one thread.
void BM_HuntOneSpeed(benchmark::State& state) {
  const VehicleModel model(tvs14_vehicle(), -1);
  for (auto _ : state) {
    auto m = model.solve(450.0);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_HuntOneSpeed)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
