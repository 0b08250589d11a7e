// The dynalist command line: `run`, `convert`, `tape dump`, `deck`, `hunt`.
#pragma once

#include "diag/exit_status.hpp"

namespace dynalist::cli {

using diag::ExitStatus;
using enum diag::ExitStatus;

// Parses the command line and runs the subcommand; returns the exit status. Every message is
// in one form: `FILE:CARD:COLUMN: error: ...`, or `dynalist SUBCOMMAND: error: ...` when no
// file is at fault (a command-line mistake too).
int main(int argc, char** argv);

}  // namespace dynalist::cli
