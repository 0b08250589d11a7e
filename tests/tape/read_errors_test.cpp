// Damaged tapes: every kind of damage is a TapeError naming the tape and the record.
#include <gtest/gtest.h>

#include "tape/crc32.hpp"
#include "tape/tape_file.hpp"
#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;

constexpr std::size_t kHeaderFrame = 8 + 29 + 12;

// Reads `bytes` as a tape and returns the error (fails the test if there is none).
TapeError read_error(const ScratchDir& dir, const std::string& bytes) {
  const auto file = dir.path() / "damaged.tape";
  write_bytes(file, bytes);
  try {
    read_tape(file);
  } catch (const TapeError& e) {
    EXPECT_EQ(e.path(), file);
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no TapeError";
  return TapeError(file, -1, "none");
}

// The byte offset where component record k (1-based) starts.
std::size_t record_start(const Tape& t, int k) {
  // The header frame's size does not depend on the count, so a tape of the first k-1
  // components is exactly the bytes ahead of record k.
  Tape prefix{t.kind, {}};
  for (int i = 0; i + 1 < k; ++i)
    prefix.components.push_back(t.components[static_cast<std::size_t>(i)]);
  return encode_tape(prefix).size();
}

TEST(TapeReadErrors, TruncatedInsideEachRecordNamesThatRecord) {
  ScratchDir dir;
  const Tape t = random_tape(3, Kind::component_data, 3);
  const std::string bytes = encode_tape(t);
  for (int k = 1; k <= 3; ++k) {
    const std::size_t start = record_start(t, k);
    for (std::size_t cut : {start + 3, start + 8, start + 20, start + 30}) {
      if (cut >= bytes.size()) continue;
      const TapeError e = read_error(dir, bytes.substr(0, cut));
      EXPECT_EQ(e.record(), k) << "cut at " << cut << ": " << e.what();
      EXPECT_NE(e.message().find("truncated"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("record " + std::to_string(k)), std::string::npos);
    }
  }
}

TEST(TapeReadErrors, TruncatedAtARecordBoundaryNamesTheMissingRecord) {
  ScratchDir dir;
  const Tape t = random_tape(4, Kind::component_data, 3);
  const std::string bytes = encode_tape(t);
  const TapeError e = read_error(dir, bytes.substr(0, record_start(t, 3)));
  EXPECT_EQ(e.record(), 3);
  EXPECT_NE(e.message().find("2 of 3"), std::string::npos) << e.what();
}

TEST(TapeReadErrors, TruncatedHeader) {
  ScratchDir dir;
  const std::string bytes = encode_tape(random_tape(5));
  const TapeError e = read_error(dir, bytes.substr(0, 30));
  EXPECT_EQ(e.record(), 0);
  EXPECT_NE(std::string(e.what()).find("header record"), std::string::npos) << e.what();
}

TEST(TapeReadErrors, CorruptedByteGivesBadCrcForThatRecord) {
  ScratchDir dir;
  const Tape t = random_tape(6, Kind::edited, 3);
  const std::string bytes = encode_tape(t);
  for (int k = 1; k <= 3; ++k) {
    std::string damaged = bytes;
    damaged[record_start(t, k) + 8 + 5] ^= 0x10;  // inside the payload
    const TapeError e = read_error(dir, damaged);
    EXPECT_EQ(e.record(), k);
    EXPECT_NE(e.message().find("bad CRC"), std::string::npos) << e.what();
  }
}

TEST(TapeReadErrors, CorruptedLengthIsCaught) {
  ScratchDir dir;
  const Tape t = random_tape(8, Kind::component_data, 2);
  std::string damaged = encode_tape(t);
  damaged[record_start(t, 2) + 6] = '\x7F';  // absurd leading length of record 2
  const TapeError e = read_error(dir, damaged);
  EXPECT_EQ(e.record(), 2);
}

TEST(TapeReadErrors, WrongMagic) {
  ScratchDir dir;
  std::string bytes = encode_tape(random_tape(9));
  bytes[8] = 'X';
  const TapeError e = read_error(dir, bytes);
  EXPECT_EQ(e.record(), 0);
  EXPECT_NE(e.message().find("wrong magic"), std::string::npos) << e.what();
  EXPECT_NE(read_error(dir, "JOB,CM250000,T300,P6.\n").message().find("wrong magic"),
            std::string::npos);
  EXPECT_NE(read_error(dir, "").message().find("empty"), std::string::npos);
}

TEST(TapeReadErrors, NewerVersionIsRefused) {
  ScratchDir dir;
  std::string bytes = encode_tape(random_tape(10));
  bytes[21] = 3;  // version 3, with a CRC that matches so only the version is wrong
  const std::uint32_t crc = crc32(std::string_view(bytes).substr(8, 29));
  for (int i = 0; i < 4; ++i)
    bytes[37 + static_cast<std::size_t>(i)] = static_cast<char>((crc >> (8 * i)) & 0xFF);
  const TapeError e = read_error(dir, bytes);
  EXPECT_EQ(e.record(), 0);
  EXPECT_NE(e.message().find("version 3 is newer"), std::string::npos) << e.what();
}

TEST(TapeReadErrors, TrailingBytesAfterTheLastRecord) {
  ScratchDir dir;
  const TapeError e =
      read_error(dir, encode_tape(random_tape(11, Kind::component_data, 2)) + "xyz");
  EXPECT_EQ(e.record(), 3);
  EXPECT_NE(e.message().find("unexpected bytes"), std::string::npos) << e.what();
}

TEST(TapeReadErrors, MissingFile) {
  ScratchDir dir;
  EXPECT_THROW(read_tape(dir.path() / "none.tape"), TapeError);
}

}  // namespace
}  // namespace dynalist::tape
