#include "tape/crc32.hpp"

#include <gtest/gtest.h>

namespace dynalist::tape {
namespace {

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

TEST(Crc32, UpdateInPiecesEqualsWhole) {
  const std::string s = "DYNALIST-TAPE component record";
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  std::uint32_t c = crc32_update(0, p, 10);
  c = crc32_update(c, p + 10, s.size() - 10);
  EXPECT_EQ(c, crc32(s));
}

}  // namespace
}  // namespace dynalist::tape
