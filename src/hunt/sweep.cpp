// run_sweep: chunks of consecutive speeds on worker threads, handed on in speed order.
#include "hunt/sweep.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "diag/diagnostic.hpp"
#include "hunt/continued_solver.hpp"
#include "numeric/gemm.hpp"
#include "numeric/segments.hpp"

namespace dynalist::hunt {

namespace {

// The one place where the sweep chooses how a model is solved from speed to speed. The
// continuation needs the truck's 1974 pencil to be regular: with damper nodes (massless,
// vehicle.hpp) every speed is solved by the segments themselves.
bool solved_by_continuation(const VehicleModel& model, SweepSolver solver) {
  return solver == SweepSolver::continuation && truck_node_names(model.vehicle()).empty();
}

}  // namespace

void run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
               const SweepConsumer& consume, const SweepOptions& options) {
  numeric::use_single_threaded_blas();  // QZ from our own threads
  const std::size_t n = speeds.size();
  const std::size_t chunks = (n + sweep_chunk - 1) / sweep_chunk;
  int threads = options.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(chunks, 1));
  // Workers solve at most this many chunks beyond the one the consumer has taken: what is
  // held at once does not grow with the grid.
  const std::size_t window = 2 * workers;

  std::mutex mutex;
  std::condition_variable solved, taken;
  std::vector<std::optional<std::vector<SpeedModes>>> ready(chunks);
  std::size_t next = 0, consumed = 0;  // guarded by mutex
  std::atomic<bool> failed{false};
  std::atomic<int> qz_starts{0}, newton{0};
  std::exception_ptr error;
  auto fail = [&](std::exception_ptr e) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::move(e);
      failed = true;
    }
    solved.notify_all();
    taken.notify_all();
  };
  auto work = [&] {
    try {
      std::optional<ContinuedSolver> continued;
      if (solved_by_continuation(model, options.solver)) continued.emplace(model);
      for (;;) {
        std::size_t c = 0;
        {
          std::unique_lock<std::mutex> lock(mutex);
          taken.wait(lock, [&] { return failed || next >= chunks || next < consumed + window; });
          if (failed || next >= chunks) break;
          c = next++;
        }
        if (continued) continued->restart();
        std::vector<SpeedModes> out;
        out.reserve(sweep_chunk);
        for (std::size_t k = c * sweep_chunk; k < std::min(n, (c + 1) * sweep_chunk); ++k) {
          if (failed) break;
          out.push_back(SpeedModes{
              speeds[k], continued ? continued->solve(speeds[k]) : model.solve(speeds[k])});
        }
        {
          std::lock_guard<std::mutex> lock(mutex);
          ready[c] = std::move(out);
        }
        solved.notify_all();
      }
      if (continued) {
        qz_starts += continued->qz_starts();
        newton += continued->newton_iterations();
      }
    } catch (...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < workers; ++t) pool.emplace_back(work);

  using clock = std::chrono::steady_clock;
  auto last_report = clock::now();
  std::size_t done = 0;
  auto report = [&](bool now) {
    if (!options.progress) return;
    if (!now && clock::now() - last_report < std::chrono::milliseconds(100)) return;
    options.progress(done, n);
    last_report = clock::now();
  };
  for (std::size_t c = 0; c < chunks; ++c) {
    SweepChunk chunk;
    chunk.first = c * sweep_chunk;
    {
      std::unique_lock<std::mutex> lock(mutex);
      while (!failed && !ready[c]) {
        if (options.progress) {
          lock.unlock();
          report(false);
          lock.lock();
        }
        solved.wait_for(lock, std::chrono::milliseconds(100));
      }
      if (failed) break;
      chunk.speeds = std::move(*ready[c]);
      ready[c].reset();
      consumed = c + 1;
    }
    taken.notify_all();
    try {
      consume(chunk);
    } catch (...) {
      fail(std::current_exception());
      break;
    }
    done += chunk.speeds.size();
    report(false);
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  report(true);
  if (options.stats) {
    options.stats->qz_starts = qz_starts.load();
    options.stats->newton_iterations = newton.load();
  }
}

std::vector<SpeedModes> run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
                                  int threads, const SweepProgress& progress, SweepSolver solver,
                                  SweepStats* stats) {
  std::vector<SpeedModes> all;
  all.reserve(speeds.size());
  run_sweep(
      model, speeds,
      [&](SweepChunk& chunk) {
        for (auto& s : chunk.speeds) all.push_back(std::move(s));
      },
      SweepOptions{threads, solver, progress, stats});
  return all;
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
