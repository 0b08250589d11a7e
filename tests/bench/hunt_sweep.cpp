// The hunting sweep of the TVS car: 1000 speeds (50 to 1548.5 ft/s), every truck mode kept,
// each speed segment 1 (truck modes) + segment 2 + segment 3 (synthesis with eigenvectors).
// tools/bench-hunt-numpy.py does the same work with numpy/scipy for comparison.
#include <benchmark/benchmark.h>

#include "hunt/hunt.hpp"
#include "hunt/sweep.hpp"
#include "hunt/vehicle.hpp"

namespace {

using namespace dynalist::hunt;

const std::vector<double>& speeds() {
  static const std::vector<double> v = speed_grid(50.0, 50.0 + 999 * 1.5, 1.5);
  return v;
}

// The sweep alone (what the numpy script times), on 1 or 2 threads.
void BM_HuntSweep1000(benchmark::State& state) {
  const VehicleModel model(tvs14_vehicle(), -1);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = run_sweep(model, speeds(), threads);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["speeds_per_s"] = benchmark::Counter(
      static_cast<double>(speeds().size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HuntSweep1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole analysis: sweep, tracking, labels and the Brent refinement of every crossing.
void BM_HuntAnalysis1000(benchmark::State& state) {
  const VehicleModel model(tvs14_vehicle(), -1);
  for (auto _ : state) {
    auto r = analyze(model, speeds(), 2);
    benchmark::DoNotOptimize(r.crossings.data());
  }
}
BENCHMARK(BM_HuntAnalysis1000)->Unit(benchmark::kMillisecond)->UseRealTime();

// One speed, one thread.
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
