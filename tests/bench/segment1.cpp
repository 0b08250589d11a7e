// Benchmark: segment 1 (compute_component_modes) on the report's truck and on random
// damped non-symmetric components of 50 to 250 free coordinates (a 2*NFREE dggev each).
#include <benchmark/benchmark.h>

#include <random>

#include "../numeric/random_system.hpp"
#include "../numeric/tvs14.hpp"
#include "numeric/segments.hpp"

namespace {

using namespace dynalist;

void BM_Segment1Truck(benchmark::State& state) {
  const deck::Component truck = numeric::testing::truck();
  deck::Origins origins;
  diag::Sink sink;
  for (auto _ : state) {
    benchmark::DoNotOptimize(numeric::compute_component_modes(truck, origins, sink));
  }
}
BENCHMARK(BM_Segment1Truck);

void BM_Segment1Random(benchmark::State& state) {
  std::mt19937 rng(3);
  const int nfree = static_cast<int>(state.range(0));
  const auto c = numeric::testing::random_component(rng, 1.0, 2, 0, nfree);
  deck::Origins origins;
  diag::Sink sink;
  for (auto _ : state) {
    benchmark::DoNotOptimize(numeric::compute_component_modes(c.component, origins, sink));
  }
  state.SetLabel(std::to_string(2 * nfree) + " states");
}
BENCHMARK(BM_Segment1Random)->Arg(50)->Arg(125)->Arg(250)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
