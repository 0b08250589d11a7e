// CheckedStream: an std::ostream over a CheckedFile, for output made a line at a time as the
// work goes (the listing of a job): buffered, and every failure a FileError thrown from the
// output operation that met it (the stream's exceptions() include badbit).
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>

#include "io/checked_file.hpp"

namespace dynalist::io {

class CheckedStream : public std::ostream {
 public:
  // Creates the file ("-": standard output); FileError if it cannot be.
  explicit CheckedStream(std::filesystem::path path);
  ~CheckedStream() override;  // unfinished: the file is removed (see CheckedFile)

  // A checkpoint: everything written so far reaches the file, and the file's offset after it
  // is returned. What is written after it may still be taken back by a process that must stop
  // at once (the job card's time limit, cli/time_limit.hpp): on a seekable file it is written
  // as the buffer fills and can be cut off at the offset; on a pipe or a terminal it is held in
  // memory until the next commit(), flush() or finish(), so the process can drop it.
  // FileError on failure.
  long long commit();
  // Commits and finishes the file (CheckedFile::finish); FileError on failure.
  void finish();

  const CheckedFile& file() const;

 private:
  class Buffer;
  std::unique_ptr<Buffer> buffer_;
};

}  // namespace dynalist::io
