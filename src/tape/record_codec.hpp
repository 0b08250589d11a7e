// The payloads of the tape's records and their framing (internal to the tape module).
// Encoding is total; decoding throws std::runtime_error with a message that the caller
// wraps into a TapeError naming the tape and the record.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "numeric/component_data.hpp"
#include "tape/tape_file.hpp"

namespace dynalist::tape::detail {

struct Header {
  std::uint32_t version = kFormatVersion;
  Kind kind = Kind::component_data;
  std::uint64_t component_count = 0;
};

// Bytes before the payload (its u64 length) and after it (u32 CRC-32, u64 length again).
inline constexpr std::size_t kFrameLead = 8;
inline constexpr std::size_t kFrameTail = 4 + 8;
inline constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;

std::string frame(std::string_view payload);

std::string encode_header(const Header& h);
// Checks the magic, the version (newer than ours is refused) and the kind.
Header decode_header(std::string_view payload);

// The component's record in a tape of format `version` (1 cannot hold static vectors).
std::string encode_component(const numeric::ComponentData& c, std::uint32_t version);
numeric::ComponentData decode_component(std::string_view payload, std::uint32_t version);

// Why a component could not be a valid record (sizes that disagree), or nullopt.
std::optional<std::string> inconsistency(const numeric::ComponentData& c);

}  // namespace dynalist::tape::detail
