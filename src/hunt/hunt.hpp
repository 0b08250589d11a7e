// The hunting commands for the CLI: `dynalist hunt` (speed sweep, mode tracking, critical
// speeds, Figure 8) and `dynalist deck` (the 1974 card deck of a vehicle at one speed).
// Both return the process exit status: 0 ok, 1 internal failure, 2 an input error (the
// vehicle file, named with its JSON path, or the options).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "hunt/analysis.hpp"
#include "hunt/result.hpp"
#include "hunt/speeds.hpp"
#include "hunt/sweep.hpp"
#include "hunt/vehicle.hpp"

namespace dynalist::hunt {

// Truck modes kept by segment 2 unless --keep says otherwise, in `hunt` and in `deck` alike:
// all of them (the synthesis is then exact; the report's Table 9 kept 6).
inline constexpr int default_keep = truck_free_modes;

struct HuntOptions {
  std::string vehicle_path;
  SpeedRange speeds;                        // FROM > 0, TO >= FROM, STEP > 0
  int keep = default_keep;                  // truck modes kept, 1..12
  std::string json_out, csv_out, plot_out;  // empty: not written; plot: OUT.png or OUT.svg
  bool progress = true;        // progress on stderr if it is a terminal and the work is slow
  std::optional<int> threads;  // empty: every core; else >= 1
  SweepSolver solver = SweepSolver::continuation;  // qz: QZ at every speed, as in 1974
};

// Reads the vehicle, sweeps (streaming the JSON and CSV rows), refines the crossings, draws
// the plot and prints the summary on `out`; diagnostics, notes and progress go to `err`.
int run_hunt(const HuntOptions& options, std::ostream& out, std::ostream& err);

struct DeckFromVehicleOptions {
  std::string vehicle_path;
  double speed = 0;         // ft/s, > 0
  std::string out;          // the deck file
  int keep = default_keep;  // truck modes kept by segment 2
};

int run_deck_from_vehicle(const DeckFromVehicleOptions& options, std::ostream& err);

}  // namespace dynalist::hunt
