// The speed sweep: at every speed the vehicle is solved as DYNALIST would (segment 1 for the
// truck at that speed, segment 2 keeping the chosen modes, segment 3 coupling front truck,
// body and rear truck), in parallel over speeds. Every speed is an independent job writing
// its own slot, so the result does not depend on the number of threads.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "hunt/modes.hpp"
#include "hunt/vehicle.hpp"
#include "numeric/component_data.hpp"
#include "numeric/results.hpp"

namespace dynalist::hunt {

class VehicleModel {
 public:
  // keep: truck modes kept (1..12), < 0 for all 12.
  VehicleModel(Vehicle vehicle, int keep);

  // Segments 1-3 at one speed (thread-safe: const, no shared mutable state).
  numeric::SynthesisResult synthesize(double speed) const;
  // The roots as hunting modes: one member of each conjugate pair (imag >= 0), real roots.
  std::vector<ModeSample> solve(double speed) const;

  const Vehicle& vehicle() const { return vehicle_; }
  int keep() const { return keep_; }

 private:
  Vehicle vehicle_;
  int keep_;
  numeric::ComponentData body_;  // the body has no speed-dependent terms: segment 1 once
  deck::Segment2 edit_;
  deck::Segment3 synthesis_;
};

// The roots of a synthesis as hunting modes (see VehicleModel::solve).
std::vector<ModeSample> hunting_modes(const numeric::SynthesisResult& r);

// Called on the calling thread about every 100 ms while the sweep runs, and once at the end.
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

// threads <= 0: std::thread::hardware_concurrency(). Exceptions of a worker are rethrown.
std::vector<SpeedModes> run_sweep(const VehicleModel& model, const std::vector<double>& speeds,
                                  int threads, const SweepProgress& progress = {});

// FROM, FROM+STEP, ... up to TO (included when it falls on the grid, within 1e-9 STEP).
std::vector<double> speed_grid(double from, double to, double step);

}  // namespace dynalist::hunt
