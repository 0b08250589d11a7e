// The hunting analysis as the sweep streams by: each speed's roots, in order, are tracked into
// modes, checked for crossings, summarised and handed to the row writers (CSV, JSON), then
// dropped. What is kept does not grow with the grid: per mode a summary, the last
// non-neutral point, a few snapshots of the tracker for the reference speed, and at most
// plot_speeds_max speeds for the plot.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "hunt/critical.hpp"
#include "hunt/result.hpp"
#include "hunt/speeds.hpp"
#include "hunt/sweep.hpp"
#include "hunt/tracking.hpp"

namespace dynalist::hunt {

// An output written row by row as the sweep goes.
class RowWriter {
 public:
  virtual ~RowWriter() = default;
  // Before the first row: what is known before the sweep (the vehicle, the grid).
  virtual void start(const HuntResult& header) = 0;
  // One speed of the grid, in order: every mode's state there (index = mode number - 1).
  virtual void row(double speed_ft_s, double speed_mph, const std::vector<ModeState>& modes) = 0;
  // After the sweep: what is known only at the end (labels, crossings, the critical speed).
  virtual void finish(const HuntResult& result) = 0;
};

// The phases after the sweep: ("crossings", refined so far, crossings), then ("outputs", 0, 0)
// before the writers finish.
using StepProgress = std::function<void(const char* phase, std::size_t done, std::size_t total)>;

class HuntAnalysis {
 public:
  // `solve` re-solves the vehicle at one speed (the refinement and the reference speed).
  HuntAnalysis(const VehicleModel& model, const SpeedGrid& grid, std::vector<RowWriter*> writers);

  // The grid's speeds in order, from index 0.
  void add(std::size_t index, SpeedModes speed);

  // Refines the crossings (to xtol ft/s), reads the labels at the reference speed and
  // finishes the writers.
  HuntResult finish(double xtol = 1e-3, const StepProgress& progress = {});

 private:
  void snapshot_for_brackets(std::size_t bracket_count_before);

  const VehicleModel& model_;
  const SpeedGrid& grid_;
  std::vector<RowWriter*> writers_;
  ModeTracker tracker_;
  CrossingDetector detector_;
  HuntResult result_;
  std::size_t mid_index_ = 0, plot_stride_ = 1;
  double mid_speed_ = 0;
  ModeTracker at_first_, at_mid_;
  // The tracker at the speed that closed each destabilizing bracket (the critical speed's
  // labels are read by tracking one step from there); only brackets that can still hold the
  // lowest crossing are kept.
  std::vector<std::pair<std::size_t, ModeTracker>> bracket_snapshots_;
};

struct AnalysisOptions {
  int threads = 0;  // <= 0: every core
  SweepSolver solver = SweepSolver::continuation;
  double xtol = 1e-3;  // ft/s, the crossings' final bracket
  SweepProgress sweep_progress = {};
  StepProgress crossing_progress = {};
};

// Sweep, tracking, crossings, labels; the rows go to `writers` as they come.
HuntResult analyze(const VehicleModel& model, const SpeedGrid& grid, const AnalysisOptions& options,
                   const std::vector<RowWriter*>& writers = {});

// The same on a grid of ft/s speeds, without writers.
HuntResult analyze(const VehicleModel& model, const std::vector<double>& speeds, int threads,
                   const SweepProgress& progress = {}, double xtol = 1e-3,
                   SweepSolver solver = SweepSolver::continuation);

}  // namespace dynalist::hunt
