// The lock of a tape directory: one job at a time mounts its tapes, as on the CDC. An
// exclusive POSIX record lock (fcntl) on the whole of DIR/tapes.lock, held by the kernel for
// the process: a job killed by SIGKILL or a crash leaves nothing behind that blocks the next.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "tape/tape_file.hpp"

namespace dynalist::tape {

inline constexpr const char* kLockFileName = "tapes.lock";

struct LockOptions {
  bool wait = true;  // false: TapeDirectoryBusy instead of waiting
  // Told once, before the job waits: "waiting for tape directory DIR, in use by process N".
  std::function<void(const std::string&)> on_wait;
};

// The directory is locked by another process and the job was told not to wait. what() is
// "not waiting for tape directory DIR, in use by process N".
class TapeDirectoryBusy : public TapeError {
 public:
  TapeDirectoryBusy(const std::filesystem::path& dir, long holder);
  const char* what() const noexcept override { return text_.c_str(); }
  long holder() const { return holder_; }  // 0: not known (a process on another machine)

 private:
  std::string text_;
  long holder_;
};

// Held from acquire() until release() or destruction. fcntl locks belong to the process, so
// one process holds one TapeLock per directory at a time (the CLI runs one job per process);
// a child process does not inherit it.
class TapeLock {
 public:
  TapeLock() = default;  // holds nothing
  // Creates the directory (with its parents) if missing, then locks it, waiting while another
  // process holds it. If the lock file cannot be created for want of permission (a read-only
  // directory or file system), returns a TapeLock that holds nothing: no job of this user can
  // commit there, and reading needs no lock. Throws TapeDirectoryBusy (options.wait false)
  // or TapeError (the directory cannot be created, the file system refuses locks).
  static TapeLock acquire(const std::filesystem::path& dir, const LockOptions& options);

  TapeLock(TapeLock&& other) noexcept;
  TapeLock& operator=(TapeLock&& other) noexcept;
  TapeLock(const TapeLock&) = delete;
  TapeLock& operator=(const TapeLock&) = delete;
  ~TapeLock() { release(); }

  bool held() const { return fd_ >= 0; }
  bool created_directory() const { return created_directory_; }
  const std::filesystem::path& path() const { return path_; }
  // remove_file: unlink the lock file first, while still holding it (the caller removes the
  // directory it created); a process waiting on it then finds the name gone and starts over.
  void release(bool remove_file = false);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool created_directory_ = false;
};

}  // namespace dynalist::tape
