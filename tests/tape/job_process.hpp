// Jobs of the real dynalist executable (DYNALIST_BINARY) running beside a test, for the tests
// of the tape directory's lock: a job's standard error comes through a pipe that the test reads
// as it arrives, so that a test synchronises on what a job says (its "waiting" line) or on the
// lock itself, never on a timer.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "tape/tape_lock.hpp"

extern char** environ;

namespace dynalist::tape::testing {

// A safety net, not a synchronisation: a test that waits this long for an event it expects
// fails instead of hanging the suite.
inline constexpr int kPatienceMs = 600'000;

class Job {
 public:
  // Starts `dynalist ARGS...`, standard output to `out`, standard input from /dev/null.
  explicit Job(const std::vector<std::string>& args,
               const std::filesystem::path& out = "/dev/null") {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    err_fd_ = fds[0];
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    std::vector<std::string> words = {DYNALIST_BINARY};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    if (::posix_spawn(&pid_, DYNALIST_BINARY, &actions, nullptr, argv.data(), environ) != 0)
      pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
  }
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  ~Job() {
    if (pid_ > 0 && status_ < 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    if (err_fd_ >= 0) ::close(err_fd_);
  }

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }
  // What the job wrote to standard error so far.
  const std::string& err() const { return err_; }

  // Reads standard error until it holds `text`; false if the job closed it first.
  bool wait_for(const std::string& text) {
    while (err_.find(text) == std::string::npos) {
      if (!read_some()) return false;
    }
    return true;
  }

  // Reaps the job (the rest of its standard error read first); the wait(2) status.
  int wait() {
    if (status_ >= 0 || pid_ <= 0) return status_;
    while (read_some()) {
    }
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    status_ = status;
    return status_;
  }
  // The exit status, -1 if the job did not exit by itself.
  int exit_status() {
    const int s = wait();
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  }

 private:
  bool read_some() {
    if (err_fd_ < 0) return false;
    pollfd p{err_fd_, POLLIN, 0};
    if (::poll(&p, 1, kPatienceMs) <= 0) return false;
    char buf[4096];
    const ssize_t n = ::read(err_fd_, buf, sizeof buf);
    if (n <= 0) return false;
    err_.append(buf, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int err_fd_ = -1;
  int status_ = -1;
  std::string err_;
};

// The tape directory's lock held by the test itself, as a script holds it: an fcntl write lock
// on the whole of DIR/tapes.lock (docs/tape.md). Not TapeLock, so that the tests check the
// program against the documented protocol rather than against itself.
class HeldLock {
 public:
  explicit HeldLock(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    fd_ = ::open((dir / kLockFileName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    struct flock l {};
    l.l_type = F_WRLCK;
    l.l_whence = SEEK_SET;
    held_ = fd_ >= 0 && ::fcntl(fd_, F_SETLK, &l) == 0;
  }
  HeldLock(const HeldLock&) = delete;
  HeldLock& operator=(const HeldLock&) = delete;
  ~HeldLock() { release(); }
  bool held() const { return held_; }
  void release() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    held_ = false;
  }

 private:
  int fd_ = -1;
  bool held_ = false;
};

// The process holding DIR's lock (fcntl F_GETLK on an open descriptor of its lock file), 0 if
// none.
inline pid_t lock_holder(int lock_fd) {
  struct flock l {};
  l.l_type = F_WRLCK;
  l.l_whence = SEEK_SET;
  if (::fcntl(lock_fd, F_GETLK, &l) != 0 || l.l_type == F_UNLCK) return 0;
  return l.l_pid;
}

// Waits until process `pid` holds the lock of the existing directory `dir`: after each change
// in the directory (inotify: a job that holds the lock writes its temporary tape next), asks
// the lock who holds it. False if `pid` has not taken it within the patience.
inline bool wait_until_locked_by(const std::filesystem::path& dir, pid_t pid) {
  const int watch = ::inotify_init1(IN_CLOEXEC);
  if (watch < 0) return false;
  ::inotify_add_watch(watch, dir.c_str(),
                      IN_CREATE | IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE);
  int lock_fd = -1;
  bool found = false;
  for (;;) {
    if (lock_fd < 0) lock_fd = ::open((dir / kLockFileName).c_str(), O_RDWR | O_CLOEXEC);
    if (lock_fd >= 0 && lock_holder(lock_fd) == pid) {
      found = true;
      break;
    }
    pollfd p{watch, POLLIN, 0};
    if (::poll(&p, 1, kPatienceMs) <= 0) break;
    char events[4096];
    if (::read(watch, events, sizeof events) <= 0) break;
  }
  if (lock_fd >= 0) ::close(lock_fd);
  ::close(watch);
  return found;
}

}  // namespace dynalist::tape::testing
