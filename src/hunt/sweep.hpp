// The speed sweep: at every speed the vehicle is solved as DYNALIST would (segment 1 for the
// truck at that speed, segment 2 keeping the chosen modes, segment 3 coupling front truck,
// body and rear truck), in parallel over chunks of consecutive speeds. Every chunk is an
// independent job, and the chunks reach the caller in the order of speed, so what the caller
// sees does not depend on the number of threads.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "hunt/modes.hpp"
#include "hunt/vehicle.hpp"
#include "hunt/vehicle_model.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"

namespace dynalist::hunt {

// Called on the calling thread about every 100 ms while the sweep runs, and once at the end;
// `done` counts the speeds handed to the consumer.
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

// How each speed is solved: continued from the previous speed (ContinuedSolver, the default;
// QZ at the start of every chunk of speeds and wherever the continuation does not converge)
// or by QZ at every speed (VehicleModel::solve), as the 1974 program would.
enum class SweepSolver { continuation, qz };

// Speeds are solved in chunks of this many consecutive grid points, each chunk from a QZ
// start: the chunks, not the threads, decide where QZ runs, so any number of threads gives
// the same bits.
inline constexpr std::size_t sweep_chunk = 100;

struct SweepStats {
  int qz_starts = 0;          // fresh starts of the continuation (truck and system; dgeev or QZ)
  int newton_iterations = 0;  // Newton steps of the continuation
};

// Consecutive speeds of the grid, speeds[first], speeds[first + 1], ...
struct SweepChunk {
  std::size_t first = 0;
  std::vector<SpeedModes> speeds;
};

// Receives every chunk once, in the order of speed, on the calling thread; it may move the
// modes out. Only a few chunks are solved ahead of it, so a consumer that keeps nothing
// keeps the sweep's memory independent of the number of speeds.
using SweepConsumer = std::function<void(SweepChunk& chunk)>;

struct SweepOptions {
  int threads = 0;  // <= 0: std::thread::hardware_concurrency()
  SweepSolver solver = SweepSolver::continuation;
  SweepProgress progress = {};
  SweepStats* stats = nullptr;
};

// Solves every speed and hands the chunks to `consume` in order. Exceptions of a worker or
// of the consumer stop the sweep and are rethrown.
void run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
               const SweepConsumer& consume, const SweepOptions& options = {});

// Every speed's modes at once (tests, benchmarks): the memory grows with the grid.
std::vector<SpeedModes> run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
                                  int threads, const SweepProgress& progress = {},
                                  SweepSolver solver = SweepSolver::continuation,
                                  SweepStats* stats = nullptr);

// FROM, FROM+STEP, ... up to TO (included when it falls on the grid, within 1e-9 STEP).
std::vector<double> speed_grid(double from, double to, double step);

}  // namespace dynalist::hunt
