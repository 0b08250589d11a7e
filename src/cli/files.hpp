// The one check of the files a command reads and writes, made by every subcommand before it
// does any work: a missing input, a directory given as a file, an output whose directory is
// missing or not writable, an output that would overwrite an input, two outputs on standard
// output. Each is an error naming the file (exit status 2), and nothing is run.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "io/checked_file.hpp"

namespace dynalist::cli {

struct OutputFile {
  std::string option;  // how the user gave it ("-o", "--json"), for the standard-output errors
  std::string path;    // "-": standard output; empty: not written
  // Why it cannot go to standard output (a picture with files beside it), or empty: it can.
  std::string not_on_standard_output = {};
};

struct CommandFiles {
  std::string command;  // "dynalist run": names the errors no single file is at fault for
  std::vector<std::string> inputs;
  std::vector<OutputFile> outputs;
  std::string not_done;  // ends an output's error: "the job was not run"
};

// Reports every problem to the sink; true when there is none.
bool check_files(const CommandFiles& files, diag::Sink& sink);

// The error of an output that failed while it was written: `PATH: error: cannot write the
// file: WHY`, or `COMMAND: error: cannot write to standard output: WHY`.
diag::Diagnostic write_error(const std::string& command, const io::FileError& e);

}  // namespace dynalist::cli
