// The dynalist executable: the signal set-up a job needs, then cli::main.
#include <csignal>

#include "cli/app.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) must not kill the job mid-tape: with SIGXFSZ ignored the
  // write fails with EFBIG instead, the tape writer reports it (TapeError, exit status 2)
  // and the job's temporary tapes are removed, leaving the earlier tapes as they were.
  std::signal(SIGXFSZ, SIG_IGN);
  return dynalist::cli::main(argc, argv);
}
