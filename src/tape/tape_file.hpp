// One tape file. The simulated magnetic tape: the component data file (segment 1 writes or appends)
// and the edited component data file (segment 2 writes, segment 3 reads). The byte format is
// described in docs/tape.md: a header record, then one record per component, each framed
// by its length before and after (like a FORTRAN unformatted sequential record) and
// checked by a CRC-32.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "numeric/component_data.hpp"

namespace dynalist::tape {

// The newest format this program reads and writes. Version 2 adds each component's static
// vectors (massless coordinates without damping, component_data.hpp); a tape none of whose
// components has any is written as version 1, byte for byte as before.
inline constexpr std::uint32_t kFormatVersion = 2;

inline constexpr char kMagic[] = "DYNALIST-TAPE";  // 13 bytes on the tape, no terminator

enum class Kind { component_data, edited };

// Upper-case words for the listing ("COMPONENT DATA FILE") and the machine name
// ("component-data" / "edited").
const char* kind_title(Kind k);
const char* kind_name(Kind k);

struct Tape {
  Kind kind = Kind::component_data;
  std::vector<numeric::ComponentData> components;
};

// The version a tape is written in: the oldest that holds all of it.
std::uint32_t format_version_for(const Tape& tape);

// Every failure to read or write a tape. record: 1-based component record, 0 = the header
// (and errors about the file as a whole: cannot open, cannot create). what() names both.
class TapeError : public std::runtime_error {
 public:
  TapeError(std::filesystem::path path, int record, std::string message);
  const std::filesystem::path& path() const { return path_; }
  int record() const { return record_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path path_;
  int record_;
  std::string message_;
};

// Reads a whole tape, checking every frame, CRC, the magic, the version and each record's
// internal consistency. Throws TapeError.
Tape read_tape(const std::filesystem::path& path);

// Writes a tape to exactly this name (no temporary, no rename), checking every write and
// the final fsync/close (disk full surfaces here). Throws TapeError; on failure the
// partial file is removed.
void write_tape_file(const std::filesystem::path& path, const Tape& tape);

// The 1-based record of the first component named `name`, or nullopt. Names compare as the
// COMNAM the listing prints (F6.2: equal to two decimals), the rule by which segment 3 finds a
// PRENAM on the tape (numeric/coupling.cpp), which takes this first one.
std::optional<int> first_record_named(const Tape& tape, double name);

// The bytes of a tape as write_tape_file writes them (for tests and tools).
std::string encode_tape(const Tape& tape);

}  // namespace dynalist::tape
