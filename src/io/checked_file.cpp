// CheckedFile: see checked_file.hpp.
#include "io/checked_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace dynalist::io {

FileError::FileError(std::filesystem::path path, std::string message)
    : std::runtime_error(path.string() + ": " + message),
      path_(std::move(path)),
      message_(std::move(message)) {}

CheckedFile::CheckedFile(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw FileError(path_, std::string("cannot create: ") + std::strerror(errno));
  struct stat st {};
  regular_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    remove_partial();  // a failed write leaves no short file behind
  }
}

void CheckedFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    if (n == 0) fail("write wrote nothing");
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void CheckedFile::finish() {
  if (::fsync(fd_) != 0 && errno != EINVAL) fail("fsync failed");  // EINVAL: /dev/null, a pipe
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) {
    const int err = errno;
    remove_partial();
    throw FileError(path_, std::string("close failed: ") + std::strerror(err));
  }
}

void CheckedFile::remove_partial() {
  if (!regular_) return;  // never /dev/null, a pipe or a terminal
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

void CheckedFile::fail(const char* what) {
  throw FileError(path_, std::string(what) + ": " + std::strerror(errno));
}

void write_file(const std::filesystem::path& path, std::string_view text) {
  CheckedFile out(path);
  out.write(text);
  out.finish();
}

}  // namespace dynalist::io
