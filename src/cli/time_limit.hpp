// The job card's T inside a long step. Between steps the job runner checks the CPU time
// itself and ends the listing normally; but one eigensolve can run for minutes, so the limit
// is also armed as RLIMIT_CPU: past T CPU seconds the kernel sends SIGXCPU and the handler
// writes the listing as it stood at the start of the step, ended by the TIME LIMIT block
// and dayfile the job runner prepared (publish), removes the job's temporary tapes, and
// leaves with exit status 3. Everything the handler uses was built before the signal, so it
// only calls write(2), open(2), ftruncate(2), lseek(2), unlink(2), rmdir(2) and _exit(2). A
// listing streamed to its file (cli/job.cpp) is cut back to where the step began, not written
// again. Only the soft limit is set (the kernel repeats SIGXCPU every second past it);
// disarm() restores it, so a program that runs several jobs in one process is not bounded by
// the first job's T.
#pragma once

#include <string>
#include <vector>

namespace dynalist::cli::time_limit {

// What the handler does if the limit strikes now.
struct Fallback {
  std::string listing;       // the whole listing to write (see listing_offset)
  std::string listing_path;  // where to: empty for standard output
  // >= 0: the listing is streamed to listing_path, whose first listing_offset bytes already
  // are the listing as it stood when this fallback was published; the handler keeps them,
  // drops whatever the step wrote after them and writes `listing` (then only the tail) there.
  long long listing_offset = -1;
  std::string message;                    // the line for standard error
  std::vector<std::string> remove_files;  // the job's temporary tapes
  std::string remove_directory;           // a tape directory the job created (rmdir if empty)
};

// Arms the limit at `seconds` of process CPU time (the kernel counts whole seconds); a
// stricter limit already in force (ulimit -t) is left as it is.
void arm(long long seconds);
// Replaces what the handler would do (the previous fallback is freed after the swap).
void publish(Fallback fallback);
// The job is ending on its own: the handler is no longer wanted (SIGXCPU ignored, the soft
// limit as it was before arm()).
void disarm();

}  // namespace dynalist::cli::time_limit
