// One tape file: reading it back with every check (framing, CRC, magic, version, counts),
// and writing it with every POSIX call checked, because a full disk or a file-size limit
// must stop the job with a message instead of leaving a short tape behind.
#include "tape/tape_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "io/checked_file.hpp"
#include "tape/crc32.hpp"
#include "tape/little_endian.hpp"
#include "tape/record_codec.hpp"

namespace dynalist::tape {

namespace {

std::string describe(const std::filesystem::path& path, int record, const std::string& message) {
  std::string where = record == 0 ? "header record" : "record " + std::to_string(record);
  return "tape " + path.string() + ": " + where + ": " + message;
}

std::uint64_t read_u64(const char* p) {
  detail::ByteReader r(std::string_view(p, 8));
  return r.u64();
}
std::uint32_t read_u32(const char* p) {
  detail::ByteReader r(std::string_view(p, 4));
  return r.u32();
}

// Reads the file's frames in order; each call returns the next payload.
class FrameReader {
 public:
  explicit FrameReader(const std::filesystem::path& path) : path_(path) {
    in_.open(path, std::ios::binary);
    if (!in_) throw TapeError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
    in_.seekg(0, std::ios::beg);
  }

  std::uint64_t size() const { return size_; }
  std::uint64_t offset() const { return offset_; }
  bool at_end() const { return offset_ == size_; }

  // The first bytes of the file, for the magic check ahead of any framing check: a file
  // that is not a tape at all should be called that, not "truncated".
  std::string peek(std::size_t n) {
    std::string s(static_cast<std::size_t>(std::min<std::uint64_t>(n, size_)), '\0');
    in_.read(s.data(), static_cast<std::streamsize>(s.size()));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset_), std::ios::beg);
    return s;
  }

  std::string next(int record) {
    const std::uint64_t left = size_ - offset_;
    if (left < detail::kFrameLead) {
      throw TapeError(path_, record,
                      "truncated: " + std::to_string(left) +
                          " bytes where a record length of 8 "
                          "should start at byte " +
                          std::to_string(offset_));
    }
    char lead[8];
    read_exact(lead, 8, record);
    const std::uint64_t length = read_u64(lead);
    if (length > left - detail::kFrameLead ||
        left - detail::kFrameLead - length < detail::kFrameTail) {
      throw TapeError(path_, record,
                      "truncated: the record announces " + std::to_string(length) +
                          " bytes at byte " + std::to_string(offset_ - 8) + " but the file has " +
                          std::to_string(size_) + " bytes");
    }
    std::string payload(static_cast<std::size_t>(length), '\0');
    read_exact(payload.data(), payload.size(), record);
    char tail[12];
    read_exact(tail, 12, record);
    const std::uint32_t stored_crc = read_u32(tail);
    const std::uint64_t trailing = read_u64(tail + 4);
    if (trailing != length) {
      throw TapeError(path_, record,
                      "record length " + std::to_string(length) + " before and " +
                          std::to_string(trailing) + " after the record disagree");
    }
    const std::uint32_t crc = crc32(payload);
    if (crc != stored_crc) {
      char buf[96];
      std::snprintf(buf, sizeof buf,
                    "bad CRC (stored %08X, computed %08X): the record is corrupted", stored_crc,
                    crc);
      throw TapeError(path_, record, buf);
    }
    return payload;
  }

 private:
  void read_exact(char* p, std::size_t n, int record) {
    in_.read(p, static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in_.gcount()) != n) {
      throw TapeError(path_, record, "read failed at byte " + std::to_string(offset_));
    }
    offset_ += n;
  }

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace

TapeError::TapeError(std::filesystem::path path, int record, std::string message)
    : std::runtime_error(describe(path, record, message)),
      path_(std::move(path)),
      record_(record),
      message_(std::move(message)) {}

const char* kind_title(Kind k) {
  return k == Kind::component_data ? "COMPONENT DATA FILE" : "EDITED COMPONENT DATA FILE";
}
const char* kind_name(Kind k) {
  return k == Kind::component_data ? "component-data" : "edited";
}

Tape read_tape(const std::filesystem::path& path) {
  FrameReader in(path);
  const std::string start = in.peek(detail::kFrameLead + detail::kMagicSize);
  if (start.size() < detail::kFrameLead || std::string_view(start).substr(detail::kFrameLead) !=
                                               std::string_view(kMagic, detail::kMagicSize)
                                                   .substr(0, start.size() - detail::kFrameLead)) {
    throw TapeError(
        path, 0,
        in.size() == 0 ? "empty file, not a DYNALIST tape" : "not a DYNALIST tape (wrong magic)");
  }
  detail::Header header;
  try {
    header = detail::decode_header(in.next(0));
  } catch (const TapeError&) {
    throw;
  } catch (const std::exception& e) {
    throw TapeError(path, 0, e.what());
  }
  Tape tape;
  tape.kind = header.kind;
  for (std::uint64_t i = 0; i < header.component_count; ++i) {
    const int record = static_cast<int>(i + 1);
    if (in.at_end()) {
      throw TapeError(path, record,
                      "truncated: the tape ends after " + std::to_string(i) + " of " +
                          std::to_string(header.component_count) + " component records");
    }
    const std::string payload = in.next(record);
    try {
      tape.components.push_back(detail::decode_component(payload, header.version));
    } catch (const std::exception& e) {
      throw TapeError(path, record, e.what());
    }
  }
  if (!in.at_end()) {
    throw TapeError(path, static_cast<int>(header.component_count + 1),
                    std::to_string(in.size() - in.offset()) +
                        " unexpected bytes after the last component record");
  }
  return tape;
}

std::uint32_t format_version_for(const Tape& tape) {
  for (const auto& c : tape.components)
    if (c.static_vectors.cols > 0) return 2;
  return 1;
}

std::optional<int> first_record_named(const Tape& tape, double name) {
  for (std::size_t i = 0; i < tape.components.size(); ++i)
    if (std::llround(tape.components[i].name * 100.0) == std::llround(name * 100.0))
      return static_cast<int>(i + 1);
  return std::nullopt;
}

std::string encode_tape(const Tape& tape) {
  const std::uint32_t version = format_version_for(tape);
  std::string out = detail::frame(detail::encode_header(
      {version, tape.kind, static_cast<std::uint64_t>(tape.components.size())}));
  for (const auto& c : tape.components) out += detail::frame(detail::encode_component(c, version));
  return out;
}

void write_tape_file(const std::filesystem::path& path, const Tape& tape) {
  for (std::size_t i = 0; i < tape.components.size(); ++i) {
    if (auto why = detail::inconsistency(tape.components[i])) {
      throw TapeError(path, static_cast<int>(i + 1), "refusing to write: " + *why);
    }
  }
  // Every write through io::CheckedFile; its errors name the record being written.
  int record = 0;
  try {
    const std::uint32_t version = format_version_for(tape);
    io::CheckedFile out(path);
    out.write(detail::frame(detail::encode_header(
        {version, tape.kind, static_cast<std::uint64_t>(tape.components.size())})));
    for (std::size_t i = 0; i < tape.components.size(); ++i) {
      record = static_cast<int>(i + 1);
      out.write(detail::frame(detail::encode_component(tape.components[i], version)));
    }
    out.finish();
  } catch (const io::FileError& e) {
    throw TapeError(path, record, e.message());
  }
}

}  // namespace dynalist::tape
