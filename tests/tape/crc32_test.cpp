// The record checksum (src/tape/crc32.hpp, Boost.CRC's crc_32_type): the CRC-32 that
// docs/tape.md names, checked against its published check value and against the CRCs stored
// in the golden tapes, which Python's zlib.crc32 computed (tests/tape/golden/).
#include "tape/crc32.hpp"

#include <gtest/gtest.h>

#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using testing::file_bytes;
using testing::golden_dir;

std::uint64_t u64_at(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < 8; ++k)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
  return v;
}

TEST(Crc32, KnownAnswerForTheCheckString) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
}

TEST(Crc32, EmptyInputIsZero) {
  EXPECT_EQ(crc32(""), 0u);
}

TEST(Crc32, OtherPublishedValues) {
  EXPECT_EQ(crc32("a"), 0xE8B7BE43u);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
}

// Each record of a golden tape: u64 length, payload, u32 CRC, u64 length again.
TEST(Crc32, EqualsEveryCrcStoredOnTheGoldenTapes) {
  int records = 0;
  for (const char* name : {"component-data.tape", "edited-component-data.tape"}) {
    const std::string bytes = file_bytes(golden_dir() / name);
    ASSERT_FALSE(bytes.empty()) << name;
    for (std::size_t at = 0; at < bytes.size(); ++records) {
      const std::size_t length = static_cast<std::size_t>(u64_at(bytes, at));
      ASSERT_LE(at + 8 + length + 12, bytes.size()) << name;
      const std::string_view payload(bytes.data() + at + 8, length);
      const std::uint64_t stored = u64_at(bytes, at + 8 + length) & 0xFFFFFFFFu;
      EXPECT_EQ(crc32(payload), stored) << name << " at byte " << at;
      at += 8 + length + 12;
    }
  }
  EXPECT_EQ(records, 5);  // two headers, three components
}

}  // namespace
}  // namespace dynalist::tape
