// The job card's T inside a step: the RLIMIT_CPU soft limit and the SIGXCPU handler that
// writes the published fallback (listing tail, messages) and removes the job's temporaries.
#include "cli/time_limit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <optional>

#include "diag/exit_status.hpp"

namespace dynalist::cli::time_limit {

namespace {

std::atomic<Fallback*> g_fallback{nullptr};
// The fallback replaced last is kept one more generation: SIGXCPU may be taken by another
// thread (OpenBLAS workers) that loaded the pointer just before the swap.
std::unique_ptr<Fallback> g_retired;
// The soft limit before the first arm(), restored by disarm().
std::optional<rlim_t> g_saved_soft;

void write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n <= 0) return;  // nothing more can be done from a signal handler
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

extern "C" void on_cpu_limit(int) {
  const Fallback* f = g_fallback.load();
  if (f) {
    if (f->listing_keep >= 0) {
      // What the step wrote after its start is cut off (/dev/null cannot be, and need not be).
      const int truncated = ::ftruncate(f->listing_fd, static_cast<off_t>(f->listing_keep));
      (void)truncated;
      ::lseek(f->listing_fd, static_cast<off_t>(f->listing_keep), SEEK_SET);
    }
    if (f->listing_fd >= 0) write_all(f->listing_fd, f->listing_tail);
    write_all(STDERR_FILENO, f->message);
    for (const std::string& path : f->remove_files) ::unlink(path.c_str());
    if (!f->remove_directory.empty()) ::rmdir(f->remove_directory.c_str());
  }
  ::_exit(diag::exit_time_limit);
}

}  // namespace

double cpu_seconds() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

void arm(long long seconds) {
  struct sigaction sa {};
  sa.sa_handler = on_cpu_limit;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGXCPU, &sa, nullptr);
  // Already past T (a program running jobs in one process): the step runner's own check
  // stops the job before its first step, with the whole listing.
  if (cpu_seconds() >= static_cast<double>(seconds)) return;
  rlimit lim{};
  if (::getrlimit(RLIMIT_CPU, &lim) != 0) return;
  const auto soft = static_cast<rlim_t>(seconds < 1 ? 1 : seconds);
  if (lim.rlim_cur != RLIM_INFINITY && soft >= lim.rlim_cur) return;  // a stricter limit rules
  if (!g_saved_soft) g_saved_soft = lim.rlim_cur;
  // The soft limit only: the kernel repeats SIGXCPU every second past it, and the hard limit
  // is left alone so that a program running several jobs (a benchmark) is not bounded for good.
  lim.rlim_cur = soft;
  ::setrlimit(RLIMIT_CPU, &lim);
}

void publish(Fallback fallback) {
  // Store the new one before retiring the old: a handler running meanwhile sees one whole.
  g_retired.reset(g_fallback.exchange(new Fallback(std::move(fallback))));
}

void disarm() {
  std::signal(SIGXCPU, SIG_IGN);
  g_retired.reset(g_fallback.exchange(nullptr));
  if (g_saved_soft) {
    rlimit lim{};
    if (::getrlimit(RLIMIT_CPU, &lim) == 0) {
      lim.rlim_cur = *g_saved_soft;
      ::setrlimit(RLIMIT_CPU, &lim);
    }
    g_saved_soft.reset();
  }
}

}  // namespace dynalist::cli::time_limit
