// The steps of one job in deck order against its tape directory (segments 1-3), printing the
// listing as they go, with the job card's time limit T around them: before each step the CPU
// time is checked and the SIGXCPU handler's fallback for that step published
// (cli/time_limit.hpp). Tapes are committed only when every step has succeeded.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "cli/input.hpp"
#include "cli/job.hpp"
#include "diag/diagnostic.hpp"
#include "diag/exit_status.hpp"
#include "io/checked_stream.hpp"
#include "listing/printer.hpp"
#include "numeric/results.hpp"

namespace dynalist::cli {

struct StepsOutcome {
  diag::ExitStatus status = diag::exit_ok;        // exit_input (its errors are in the sink) or
                                                  // exit_time_limit (the TIME LIMIT error too)
  diag::SourceRef stopped_at;                     // the step the time limit stopped
  std::vector<numeric::SynthesisResult> results;  // segment 3's, kept only for --json
};

// The listing's end: the error block at `stop` giving `why` (none if stop is null), then the
// dayfile with its status line.
void print_job_end(listing::Printer& printer, const LoadedJob& job, const diag::SourceRef* stop,
                   const std::string& why, double cpu_seconds, const std::string& status);
inline constexpr const char* kTimeLimitReason = "TIME LIMIT: THE JOB CARD'S T WAS EXCEEDED";

// `listing` is the stream `printer` writes to; `err` hears that the job waits for its tape
// directory. An io::FileError from the listing is not caught (the job stops and its tapes are
// not committed).
StepsOutcome run_steps(const RunOptions& options, LoadedJob& job, listing::Printer& printer,
                       io::CheckedStream& listing, diag::Sink& sink, std::ostream& err);

}  // namespace dynalist::cli
