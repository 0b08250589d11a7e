// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), the checksum of every tape record.
// Table-driven, the table built at compile time, so the tape format depends on no library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace dynalist::tape {

namespace detail {
constexpr std::array<std::uint32_t, 256> make_crc32_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    table[n] = c;
  }
  return table;
}
inline constexpr std::array<std::uint32_t, 256> crc32_table = make_crc32_table();
}  // namespace detail

// Continues a running CRC: crc32_update(crc32_update(0, a), b) == crc32(a + b).
constexpr std::uint32_t crc32_update(std::uint32_t crc, const unsigned char* data,
                                     std::size_t size) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) {
    crc = detail::crc32_table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  }
  return ~crc;
}

constexpr std::uint32_t crc32(std::string_view bytes) {
  std::uint32_t crc = ~0u;
  for (char ch : bytes) {
    crc = detail::crc32_table[(crc ^ static_cast<unsigned char>(ch)) & 0xFFu] ^ (crc >> 8);
  }
  return ~crc;
}

static_assert(crc32("123456789") == 0xCBF43926u, "CRC-32/IEEE check value");

}  // namespace dynalist::tape
