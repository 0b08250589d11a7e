// The checksum of every tape record: CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320,
// init and final xor 0xFFFFFFFF), Boost.CRC's crc_32_type.
#pragma once

#include <boost/crc.hpp>
#include <cstdint>
#include <string_view>

namespace dynalist::tape {

inline std::uint32_t crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace dynalist::tape
