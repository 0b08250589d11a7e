// `dynalist deck` and `dynalist hunt`: the hunting analysis of section 5 of the report.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "hunt/hunt.hpp"

namespace dynalist::cli {

void add_hunting_commands(CLI::App& app, int& status) {
  static hunt::DeckFromVehicleOptions deck;
  auto* deck_cmd = app.add_subcommand("deck", "write the 1974 card deck of a vehicle at one speed");
  deck_cmd->add_option("vehicle", deck.vehicle_path, "VEHICLE.json")->required();
  deck_cmd->add_option("--speed", deck.speed, "speed in ft/s")->required();
  deck_cmd->add_option("-o,--output", deck.out, "the deck file")->required();
  deck_cmd->add_option("--keep", deck.keep, "truck modes kept by segment 2 (1-12)")
      ->capture_default_str();
  deck_cmd->callback([&status] { status = hunt::run_deck_from_vehicle(deck, std::cerr); });

  static hunt::HuntOptions hunt_options;
  static std::string speeds;
  static int threads = 0;
  auto* hunt_cmd =
      app.add_subcommand("hunt", "speed sweep: tracked modes, critical speeds, hunting plot");
  hunt_cmd->add_option("vehicle", hunt_options.vehicle_path, "VEHICLE.json")->required();
  hunt_cmd->add_option("--speeds", speeds, "FROM:TO:STEP in ft/s, or mph:FROM:TO:STEP in mph")
      ->required();
  hunt_cmd->add_option("--keep", hunt_options.keep, "keep the N lowest modes per truck (1-12)")
      ->capture_default_str();
  hunt_cmd->add_option("--json", hunt_options.json_out, "write the results as JSON");
  hunt_cmd->add_option("--csv", hunt_options.csv_out, "write one CSV row per speed and mode");
  hunt_cmd->add_option("--plot", hunt_options.plot_out,
                       "draw the hunting plot (OUT.svg or OUT.png)");
  auto* threads_option =
      hunt_cmd->add_option("--threads", threads, "worker threads (default: every core)");
  static const std::map<std::string, hunt::SweepSolver> solvers = {
      {"continuation", hunt::SweepSolver::continuation}, {"qz", hunt::SweepSolver::qz}};
  hunt_cmd
      ->add_option("--solver", hunt_options.solver,
                   "continuation (default: each speed from the last, QZ to restart) or qz (QZ at "
                   "every speed, as in 1974)")
      ->transform(CLI::CheckedTransformer(solvers, CLI::ignore_case));
  hunt_cmd->callback([&status, threads_option] {
    const auto range = hunt::parse_speed_range(speeds);
    if (!range) {
      std::cerr << "dynalist hunt: error: --speeds takes FROM:TO:STEP in ft/s or "
                   "mph:FROM:TO:STEP in mph, not '"
                << speeds << "'\n";
      status = exit_input;
      return;
    }
    hunt_options.speeds = *range;
    if (threads_option->count() > 0) hunt_options.threads = threads;
    status = hunt::run_hunt(hunt_options, std::cout, std::cerr);
  });
}

}  // namespace dynalist::cli
