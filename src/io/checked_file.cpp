// CheckedFile: see checked_file.hpp.
#include "io/checked_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <system_error>
#include <utility>

namespace dynalist::io {

FileError::FileError(std::filesystem::path path, std::string message)
    : std::runtime_error(
          (is_standard_output(path) ? std::string("standard output") : path.string()) + ": " +
          message),
      path_(std::move(path)),
      message_(std::move(message)) {}

bool is_standard_output(const std::filesystem::path& path) {
  return path == kStandardOutput;
}

CheckedFile::CheckedFile(std::filesystem::path path)
    : path_(std::move(path)), standard_output_(is_standard_output(path_)) {
  if (standard_output_) {
    std::cout.flush();  // what the program printed through std::cout comes first
    fd_ = STDOUT_FILENO;
  } else {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw FileError(path_, std::string("cannot create: ") + std::strerror(errno));
  }
  struct stat st {};
  regular_ = !standard_output_ && ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
  seekable_ = ::lseek(fd_, 0, SEEK_CUR) >= 0;
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0 && !standard_output_) {
    ::close(fd_);
    remove_partial();  // a failed write leaves no short file behind
  }
}

std::string CheckedFile::name() const {
  return standard_output_ ? std::string("standard output") : path_.string();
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
  if (standard_output_) {
    fd_ = -1;
    return;
  }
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
