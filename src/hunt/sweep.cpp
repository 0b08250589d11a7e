#include "hunt/sweep.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "hunt/continued_solver.hpp"
#include "numeric/gemm.hpp"

namespace dynalist::hunt {

namespace {

// The one place where the sweep chooses how a model is solved from speed to speed. The
// continuation needs the truck's 1974 pencil to be regular: with damper nodes (massless,
// vehicle.hpp) every speed is solved by the segments themselves.
bool solved_by_continuation(const VehicleModel& model, SweepSolver solver) {
  return solver == SweepSolver::continuation && truck_node_names(model.vehicle()).empty();
}

}  // namespace

std::vector<SpeedModes> run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
                                  int threads, const SweepProgress& progress, SweepSolver solver,
                                  SweepStats* stats) {
  numeric::use_single_threaded_blas();  // QZ from our own threads
  const std::size_t n = speeds.size();
  const std::size_t chunks = (n + sweep_chunk - 1) / sweep_chunk;
  std::vector<SpeedModes> out(n);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(chunks, 1));
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::atomic<int> qz_starts{0}, newton{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      std::optional<ContinuedSolver> continued;
      if (solved_by_continuation(model, solver)) continued.emplace(model);
      for (;;) {
        const std::size_t c = next.fetch_add(1);
        if (c >= chunks || failed.load()) break;
        if (continued) continued->restart();
        for (std::size_t k = c * sweep_chunk; k < std::min(n, (c + 1) * sweep_chunk); ++k) {
          if (failed.load()) break;
          out[k] = SpeedModes{speeds[k],
                              continued ? continued->solve(speeds[k]) : model.solve(speeds[k])};
          done.fetch_add(1);
        }
      }
      if (continued) {
        qz_starts += continued->qz_starts();
        newton += continued->newton_iterations();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < workers; ++t) pool.emplace_back(work);
  if (progress) {
    while (done.load() < n && !failed.load()) {
      progress(done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(n, n);
  if (stats) {
    stats->qz_starts = qz_starts.load();
    stats->newton_iterations = newton.load();
  }
  return out;
}

std::vector<double> speed_grid(double from, double to, double step) {
  if (!(step > 0) || !std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step)) {
    throw std::invalid_argument("speed_grid: need finite FROM, TO and STEP > 0");
  }
  std::vector<double> v;
  const double count = std::floor((to - from) / step + 1e-9);
  if (count < 0) return v;
  if (count > 1e7) throw std::invalid_argument("speed_grid: more than 10 million speeds");
  const auto n = static_cast<long long>(count);
  for (long long k = 0; k <= n; ++k) v.push_back(from + static_cast<double>(k) * step);
  return v;
}

}  // namespace dynalist::hunt
