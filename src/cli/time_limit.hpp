// The job card's T inside a long step. Between steps the step runner (cli/step_runner.hpp)
// checks the CPU time itself and ends the listing normally; but one eigensolve can run for
// minutes, so the limit is also armed as RLIMIT_CPU: past T CPU seconds the kernel sends
// SIGXCPU and the handler ends the listing as it stood at the start of the step with the
// TIME LIMIT block and dayfile the step runner prepared (publish), removes the job's temporary
// tapes, and leaves with exit status 3. Everything the handler uses was built before the
// signal, so it only calls write(2), ftruncate(2), lseek(2), unlink(2), rmdir(2) and _exit(2).
// Only the soft limit is set (the kernel repeats SIGXCPU every second past it); disarm()
// restores it, so a program that runs several jobs in one process is not bounded by the first
// job's T.
#pragma once

#include <string>
#include <vector>

namespace dynalist::cli::time_limit {

// What the handler does if the limit strikes now.
struct Fallback {
  int listing_fd = -1;  // the listing's file (io::CheckedStream::file())
  // >= 0: the file is cut back to this size first (what the step wrote after its start);
  // -1: it cannot be (a pipe), and nothing of the step reached it.
  long long listing_keep = -1;
  std::string listing_tail;               // the TIME LIMIT block and the dayfile
  std::string message;                    // for standard error
  std::vector<std::string> remove_files;  // the job's temporary tapes
  std::string remove_directory;           // a tape directory the job created (rmdir if empty)
};

// The CPU time of the process so far (every thread), in seconds.
double cpu_seconds();

// Arms the limit at `seconds` of process CPU time (the kernel counts whole seconds); a
// stricter limit already in force (ulimit -t) is left as it is.
void arm(long long seconds);
// Replaces what the handler would do (the previous fallback is freed after the swap).
void publish(Fallback fallback);
// The job is ending on its own: the handler is no longer wanted (SIGXCPU ignored, the soft
// limit as it was before arm()).
void disarm();

}  // namespace dynalist::cli::time_limit
