#include "cli/time_limit.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <memory>

namespace dynalist::cli::time_limit {

namespace {

std::atomic<Fallback*> g_fallback{nullptr};
// The fallback replaced last is kept one more generation: SIGXCPU may be taken by another
// thread (OpenBLAS workers) that loaded the pointer just before the swap.
std::unique_ptr<Fallback> g_retired;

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
    int fd = STDOUT_FILENO;
    if (!f->listing_path.empty())
      fd = ::open(f->listing_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) write_all(fd, f->listing);
    write_all(STDERR_FILENO, f->message);
    for (const std::string& path : f->remove_files) ::unlink(path.c_str());
    if (!f->remove_directory.empty()) ::rmdir(f->remove_directory.c_str());
  }
  ::_exit(3);  // exit_time_limit (cli/app.hpp)
}

}  // namespace

void arm(long long seconds) {
  struct sigaction sa {};
  sa.sa_handler = on_cpu_limit;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGXCPU, &sa, nullptr);
  rlimit lim{};
  ::getrlimit(RLIMIT_CPU, &lim);
  const auto soft = static_cast<rlim_t>(seconds < 1 ? 1 : seconds);
  if (lim.rlim_max != RLIM_INFINITY && soft >= lim.rlim_max) return;  // a stricter limit rules
  lim.rlim_cur = soft;
  const auto hard = static_cast<rlim_t>(soft + kHardGraceSeconds);
  if (lim.rlim_max == RLIM_INFINITY || hard < lim.rlim_max) lim.rlim_max = hard;
  ::setrlimit(RLIMIT_CPU, &lim);
}

void publish(Fallback fallback) {
  // Store the new one before retiring the old: a handler running meanwhile sees one whole.
  g_retired.reset(g_fallback.exchange(new Fallback(std::move(fallback))));
}

void disarm() {
  std::signal(SIGXCPU, SIG_IGN);
  g_retired.reset(g_fallback.exchange(nullptr));
}

}  // namespace dynalist::cli::time_limit
