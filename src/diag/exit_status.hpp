// The exit statuses of every dynalist command, declared once for the whole program.
#pragma once

namespace dynalist::diag {

// 0 success (warnings and notes may have been printed), 1 internal failure (a bug), 2 an error
// in the input (deck, JSON model, vehicle file, tape, command line, an output that cannot be
// written), 3 the job ran past the time limit T of its job card, 4 `compare` found numbers
// that differ beyond the tolerance.
enum ExitStatus : int {
  exit_ok = 0,
  exit_internal = 1,
  exit_input = 2,
  exit_time_limit = 3,
  exit_differs = 4
};

}  // namespace dynalist::diag
