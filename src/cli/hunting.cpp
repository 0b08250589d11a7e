// `dynalist deck` and `dynalist hunt`: the hunting analysis of section 5 of the report.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/files.hpp"
#include "hunt/hunt.hpp"

namespace dynalist::cli {

namespace {

// The shared check of the files (cli/files.hpp), before any work; false after printing why.
bool files_ok(const CommandFiles& files) {
  diag::Sink sink;
  if (check_files(files, sink)) return true;
  diag::print(std::cerr, sink.all());
  return false;
}

}  // namespace

void add_hunting_commands(CLI::App& app, int& status) {
  static hunt::DeckFromVehicleOptions deck;
  auto* deck_cmd = app.add_subcommand("deck", "write the 1974 card deck of a vehicle at one speed");
  deck_cmd->add_option("vehicle", deck.vehicle_path, "VEHICLE.json")->required();
  deck_cmd->add_option("--speed", deck.speed, "speed in ft/s")->required();
  deck_cmd->add_option("-o,--output", deck.out, "the deck file (- for standard output)")
      ->required();
  deck_cmd
      ->add_option("--keep", deck.keep,
                   "truck modes kept by segment 2 (1-12, more with damper nodes)")
      ->capture_default_str();
  deck_cmd->callback([&status] {
    if (!files_ok({"dynalist deck", {deck.vehicle_path}, {{"-o", deck.out}}, {}})) {
      status = exit_input;
      return;
    }
    status = hunt::run_deck_from_vehicle(deck, std::cerr);
  });

  static hunt::HuntOptions hunt_options;
  static std::string speeds;
  static int threads = 0;
  auto* hunt_cmd =
      app.add_subcommand("hunt", "speed sweep: tracked modes, critical speeds, hunting plot");
  hunt_cmd->add_option("vehicle", hunt_options.vehicle_path, "VEHICLE.json")->required();
  hunt_cmd->add_option("--speeds", speeds, "FROM:TO:STEP in ft/s, or mph:FROM:TO:STEP in mph")
      ->required();
  hunt_cmd
      ->add_option("--keep", hunt_options.keep,
                   "keep the N lowest modes per truck (1-12, more with damper nodes)")
      ->capture_default_str();
  hunt_cmd->add_option("--json", hunt_options.json_out,
                       "write the results as JSON to this file (- for standard output)");
  hunt_cmd->add_option("--csv", hunt_options.csv_out,
                       "write one CSV row per speed and mode to this file (- for standard output)");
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
      ->transform(CLI::CheckedTransformer(solvers, CLI::ignore_case).description(""))
      ->type_name("continuation|qz");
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
    const CommandFiles files{
        "dynalist hunt",
        {hunt_options.vehicle_path},
        {{"--json", hunt_options.json_out},
         {"--csv", hunt_options.csv_out},
         {"--plot", hunt_options.plot_out, "the picture has its OUT.gp and OUT.dat beside it"}},
        "the sweep was not run"};
    if (!files_ok(files)) {
      status = exit_input;
      return;
    }
    // With the JSON or the CSV on standard output, the summary goes to standard error.
    const bool data_on_stdout = hunt_options.json_out == "-" || hunt_options.csv_out == "-";
    status = hunt::run_hunt(hunt_options, data_on_stdout ? std::cerr : std::cout, std::cerr);
  });
}

}  // namespace dynalist::cli
