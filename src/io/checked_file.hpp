// The one file type every output of dynalist is written through (listings, JSON, CSV, plots,
// tape temporaries): POSIX calls, so that every failure (a full disk, a file-size limit, a
// missing directory) has an errno and stops the work with a message, and a file that failed
// half-way is removed instead of being left behind short. "-" is standard output.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dynalist::io {

// A failed create, write, fsync or close: what() is "PATH: WHAT: strerror".
class FileError : public std::runtime_error {
 public:
  FileError(std::filesystem::path path, std::string message);
  const std::filesystem::path& path() const { return path_; }
  // The failure without the path ("write failed: No space left on device").
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path path_;
  std::string message_;
};

// The path every dynalist command reads as "standard output" where it writes a file.
inline constexpr const char* kStandardOutput = "-";
bool is_standard_output(const std::filesystem::path& path);

class CheckedFile {
 public:
  // Creates (or truncates) the file; "-" is standard output. FileError if it cannot be created.
  explicit CheckedFile(std::filesystem::path path);
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;
  // Unfinished (an exception on the way): closes and removes the file (a regular file only).
  ~CheckedFile();

  // Writes every byte (retrying short writes and EINTR) or throws FileError.
  void write(std::string_view bytes);
  // Flushes to the disk (fsync, where a delayed-allocation file system may report ENOSPC
  // only now) and closes; FileError on failure, and the file is removed. Standard output
  // is neither synced nor closed.
  void finish();

  const std::filesystem::path& path() const { return path_; }
  // "standard output" for "-", else the path.
  std::string name() const;
  // The file descriptor, for a process that must write at once (cli/time_limit.hpp).
  int fd() const { return fd_; }
  // Whether what was written can be cut back (ftruncate): a regular file or /dev/null, not a
  // pipe or a terminal.
  bool seekable() const { return seekable_; }

 private:
  [[noreturn]] void fail(const char* what);
  void remove_partial();
  std::filesystem::path path_;
  int fd_ = -1;
  bool standard_output_ = false;
  bool regular_ = false;  // only a regular file is removed when the write fails
  bool seekable_ = false;
};

// The whole text written through a CheckedFile.
void write_file(const std::filesystem::path& path, std::string_view text);

}  // namespace dynalist::io
