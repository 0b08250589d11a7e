// Fuzzes the tape reader: any file content must give a Tape or a TapeError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "tape/tape.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dynalist-fuzz-tape-" + std::to_string(getpid());
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    (void)dynalist::tape::read_tape(path);
  } catch (const dynalist::tape::TapeError&) {
  }
  return 0;
}
