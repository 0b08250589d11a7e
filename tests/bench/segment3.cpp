// Benchmark: segment 3 against the bare LAPACK call it is built on (target: a synthesis of
// >= 500 states within 1.3x of dggev / zggev on a matrix of the same order), Table 9, and
// a 1000-speed hunting sweep of the directly coupled 28-state TVS car (target well under
// a second).
#include <benchmark/benchmark.h>

#include <numeric>
#include <random>

#include "../numeric/random_system.hpp"
#include "../numeric/tvs14.hpp"
#include "direct.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"

namespace {

using namespace dynalist;
using numeric::SynthesisOptions;

void BM_SynthesizeTable9(benchmark::State& state) {
  const std::vector<numeric::ComponentData> file = {
      numeric::compute_component_modes(numeric::testing::truck()).value(),
      numeric::compute_component_modes(numeric::testing::body()).value()};
  const auto edited = numeric::edit_modes(file, numeric::testing::table9_edit()).value();
  const deck::Segment3 syn = numeric::testing::table7();
  for (auto _ : state) benchmark::DoNotOptimize(numeric::synthesize(edited, syn).value());
}
BENCHMARK(BM_SynthesizeTable9);

// Body (4 rigid + 20 free) and two trucks (2 constraint + 118 free), every mode kept:
// 2*4 + 40 + 2*236 = 520 states.
struct Large {
  std::vector<numeric::ComponentData> edited;
  deck::Segment3 syn;
};

const Large& large() {
  static const Large l = [] {
    std::mt19937 rng(5);
    const auto body = numeric::testing::random_component(rng, 2.0, 0, 4, 20);
    const auto truck = numeric::testing::random_component(rng, 1.0, 2, 0, 118);
    Large out;
    out.syn = numeric::testing::random_constraints(rng, body, truck);
    std::vector<numeric::ComponentData> file = {
        numeric::compute_component_modes(truck.component).value(),
        numeric::compute_component_modes(body.component).value()};
    deck::Segment2 all;
    for (const auto& c : file) {
      all.nmode2.push_back(c.mode_count());
      std::vector<int> modes(static_cast<std::size_t>(c.mode_count()));
      std::iota(modes.begin(), modes.end(), 1);
      all.modes.push_back(modes);
    }
    out.edited = numeric::edit_modes(file, all).value();
    return out;
  }();
  return l;
}

void BM_Synthesize520(benchmark::State& state) {
  const Large& l = large();
  SynthesisOptions options;
  options.form =
      state.range(0) ? SynthesisOptions::Form::real_only : SynthesisOptions::Form::complex_only;
  options.keep_system_matrices = false;  // as `dynalist run` for IFOUT=0
  int size = 0;
  for (auto _ : state) {
    const auto r = numeric::synthesize(l.edited, l.syn, options).value();
    size = r.system_size;
    benchmark::DoNotOptimize(r.roots.data());
  }
  state.SetLabel(std::string(state.range(0) ? "real" : "complex") + " form, " +
                 std::to_string(size) + " states");
}
BENCHMARK(BM_Synthesize520)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The bare eigensolution (right vectors) of the very pencil BM_Synthesize520 assembles.
void BM_BareGgev520(benchmark::State& state) {
  const Large& l = large();
  SynthesisOptions options;
  options.form =
      state.range(0) ? SynthesisOptions::Form::real_only : SynthesisOptions::Form::complex_only;
  const auto r = numeric::synthesize(l.edited, l.syn, options).value();
  if (state.range(0)) {
    const Eigen::MatrixXd a = numeric::view(r.a_real), b = numeric::view(r.b_real);
    numeric::RealGeneralizedEigenSolver solver;
    for (auto _ : state) benchmark::DoNotOptimize(solver.compute(b, -a));
  } else {
    const Eigen::MatrixXcd a = numeric::view(r.a_complex), b = numeric::view(r.b_complex);
    numeric::ComplexGeneralizedEigenSolver solver;
    for (auto _ : state) benchmark::DoNotOptimize(solver.compute(b, -a));
  }
  state.SetLabel(state.range(0) ? "dggev" : "zggev");
}
BENCHMARK(BM_BareGgev520)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// Table 1's speed-dependent creep damping: 2f/V (wheelset lateral), 2 f a^2 / V (yaw).
deck::Matrix truck_damping(double v) {
  deck::Matrix c = numeric::testing::truck().damp;
  const double f = 3.0e6, a = 2.5;
  for (int w : {0, 4}) c(w, w) = 2.0 * f / v, c(w + 1, w + 1) = 2.0 * f * a * a / v;
  return c;
}

void BM_TvsSpeedSweep1000(benchmark::State& state) {
  const std::vector<numeric::ComponentData> file = {
      numeric::compute_component_modes(numeric::testing::truck()).value(),
      numeric::compute_component_modes(numeric::testing::body()).value()};
  const auto system = reference::couple_directly(file, numeric::testing::table7());
  const deck::Matrix body_c = file[1].damping;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      const double v = 50.0 + 0.5 * i;
      const deck::Matrix tc = truck_damping(v);
      const deck::Matrix c = reference::reduce_spatial(system, {tc, body_c, tc});
      benchmark::DoNotOptimize(reference::system_roots(system.mass, c, system.stiffness));
    }
  }
  state.SetLabel("1000 speeds, 28 states");
}
BENCHMARK(BM_TvsSpeedSweep1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
