// The dynalist command line: `run`, `convert`, `tape dump`, `deck`, `hunt`.
#pragma once

namespace dynalist::cli {

// Exit status: 0 success, 1 internal failure, 2 deck/input error, 3 job time limit (T on the
// job card) exceeded, 4 `compare` found numbers that differ beyond the tolerance.
enum ExitStatus : int { exit_ok = 0, exit_internal = 1, exit_input = 2, exit_time_limit = 3 };
inline constexpr int exit_differs = 4;

int main(int argc, char** argv);

}  // namespace dynalist::cli
