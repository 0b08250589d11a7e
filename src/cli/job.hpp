// `dynalist run`: one job as the CDC ran it. Steps run in deck order against the tape
// directory; the listing is printed as the job goes; tapes are committed only when the
// whole job succeeded, so a failing job never damages an existing tape.
#pragma once

#include <iosfwd>
#include <string>

#include "card/reader.hpp"

namespace dynalist::cli {

struct RunOptions {
  std::string input;         // deck or JSON model
  std::string listing_out;   // empty or "-": standard output
  std::string results_json;  // empty: none; "-": standard output
  std::string tape_dir;      // empty: <deck without extension>.tapes next to the deck
  card::ReadOptions read;
  bool reproducible = false;  // fixed date and CPU time in the listing (regression tests)
  bool no_wait = false;       // a tape directory in use by another job stops the job (exit 2)
  bool verbose = false;       // routine notes too (the character set of an 029 deck)
};

std::string default_tape_dir(const std::string& input);

// Reads the job, runs its steps, renders the listing's end; returns the exit status
// (diag/exit_status.hpp).
int run_job(const RunOptions& options, std::ostream& err);

}  // namespace dynalist::cli
