// The hunting commands for the CLI: `dynalist hunt` (speed sweep, mode tracking, critical
// speeds, Figure 8) and `dynalist deck` (the 1974 card deck of a vehicle at one speed).
// Both return the process exit status: 0 ok, 1 internal failure, 2 an input error (the
// vehicle file, named with its JSON path, or the options).
#pragma once

#include <iosfwd>
#include <string>

#include "hunt/result.hpp"
#include "hunt/sweep.hpp"

namespace dynalist::hunt {

struct HuntOptions {
  std::string vehicle_path;
  double from = 0, to = 0, step = 0;        // ft/s; from > 0, to >= from, step > 0
  int keep = -1;                            // truck modes kept, 1..12; -1: all 12
  std::string json_out, csv_out, plot_out;  // empty: not written; plot: OUT.png or OUT.svg
  bool progress = true;  // a progress bar on stderr if it is a terminal and the sweep is slow
  int threads = 0;       // 0: every core
  SweepSolver solver = SweepSolver::continuation;  // qz: QZ at every speed, as in 1974
};

// Reads the vehicle, sweeps, tracks, refines the crossings, writes the outputs and prints the
// summary on `out`; diagnostics and the progress bar go to `err`.
int run_hunt(const HuntOptions& options, std::ostream& out, std::ostream& err);

struct DeckFromVehicleOptions {
  std::string vehicle_path;
  double speed = 0;  // ft/s, > 0
  std::string out;   // the deck file
  int keep = 6;      // truck modes kept by segment 2 (the report kept 6 for Table 9)
};

int run_deck_from_vehicle(const DeckFromVehicleOptions& options, std::ostream& err);

// The analysis without files: sweep, tracking, labels, refined crossings (xtol ft/s).
HuntResult analyze(const VehicleModel& model, const std::vector<double>& speeds, int threads,
                   const SweepProgress& progress = {}, double xtol = 1e-3,
                   SweepSolver solver = SweepSolver::continuation);

}  // namespace dynalist::hunt
