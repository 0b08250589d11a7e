// TapeLock: fcntl(F_SETLK / F_SETLKW) on DIR/tapes.lock; F_GETLK names the holder.
#include "tape/tape_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace dynalist::tape {

namespace fs = std::filesystem;

namespace {

struct flock whole_file(short type) {
  struct flock l {};
  l.l_type = type;
  l.l_whence = SEEK_SET;  // l_start = l_len = 0: the whole file, however long
  return l;
}

// The process holding a lock that conflicts with ours: its pid, 0 if not known (NFS may not
// say), -1 if the lock was released meanwhile.
long holder(int fd) {
  struct flock l = whole_file(F_WRLCK);
  if (::fcntl(fd, F_GETLK, &l) != 0) return 0;
  if (l.l_type == F_UNLCK) return -1;
  return l.l_pid > 0 ? static_cast<long>(l.l_pid) : 0;
}

std::string in_use(const fs::path& dir, long pid) {
  return "tape directory " + (dir.empty() ? std::string(".") : dir.string()) +
         (pid > 0 ? ", in use by process " + std::to_string(pid) : ", in use by another process");
}

// Whether `path` still names the file open as fd: a job that created the directory and
// failed removes the lock file (while holding it), and whoever waited on it must start over.
bool still_named(int fd, const fs::path& path) {
  struct stat open_file;
  struct stat named;
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 &&
         open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what, int err) {
  throw TapeError(
      path, 0,
      what + " " + path.string() + ": " + std::strerror(err) + " (docs/tape.md, \"Limits\")");
}

}  // namespace

TapeDirectoryBusy::TapeDirectoryBusy(const fs::path& dir, long holder)
    : TapeError(dir / kLockFileName, 0, in_use(dir, holder)),
      text_("not waiting for " + in_use(dir, holder)),
      holder_(holder) {}

TapeLock TapeLock::acquire(const fs::path& dir, const LockOptions& options) {
  TapeLock lock;
  lock.path_ = dir / kLockFileName;
  bool told = false;
  for (;;) {
    std::error_code ec;
    if (!dir.empty() && !fs::is_directory(dir, ec)) {
      // create_directories reports a regular file in the way as an error, as it should.
      if (fs::create_directories(dir, ec)) lock.created_directory_ = true;
      if (ec) throw TapeError(lock.path_, 0, "cannot create the tape directory: " + ec.message());
    }
    const int fd = ::open(lock.path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      if (err == ENOENT) continue;  // the directory was removed meanwhile: create it again
      if (err == EACCES || err == EPERM || err == EROFS) return TapeLock{};
      fail(lock.path_, "cannot open the lock file", err);
    }
    struct flock l = whole_file(F_WRLCK);
    if (::fcntl(fd, F_SETLK, &l) != 0) {
      const int err = errno;
      if (err != EACCES && err != EAGAIN) {
        ::close(fd);
        fail(lock.path_, "cannot lock", err);
      }
      const long pid = holder(fd);
      if (pid < 0) {  // released between the two calls: try again
        ::close(fd);
        continue;
      }
      if (!options.wait) {
        ::close(fd);
        throw TapeDirectoryBusy(dir, pid);
      }
      if (!told && options.on_wait) options.on_wait("waiting for " + in_use(dir, pid));
      told = true;
      int rc = 0;
      while ((rc = ::fcntl(fd, F_SETLKW, &l)) != 0 && errno == EINTR) {
      }
      if (rc != 0) {
        const int wait_err = errno;
        ::close(fd);
        fail(lock.path_, "cannot lock", wait_err);
      }
    }
    if (!still_named(fd, lock.path_)) {
      ::close(fd);
      continue;
    }
    lock.fd_ = fd;
    return lock;
  }
}

TapeLock::TapeLock(TapeLock&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      created_directory_(other.created_directory_) {}

TapeLock& TapeLock::operator=(TapeLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    created_directory_ = other.created_directory_;
  }
  return *this;
}

void TapeLock::release(bool remove_file) {
  if (fd_ < 0) return;
  if (remove_file && still_named(fd_, path_)) ::unlink(path_.c_str());
  ::close(std::exchange(fd_, -1));  // closing the file releases the process's lock on it
}

}  // namespace dynalist::tape
