// The 026 and 029 keypunch character sets: the 17 hole patterns whose character differs,
// as DtCyber's asciiTo026/asciiTo029 tables give them (DECK.md). A card punched on an 026
// and read as 029 text shows the 029 character for each hole pattern; translating it back
// gives the character the 026 keypunch printed on the card (e.g. '#' -> '=', '%' -> '(').
#pragma once

#include <array>
#include <string_view>

namespace dynalist::card {

struct PunchPair {
  std::string_view holes;  // punch code, rows as DtCyber writes them
  char c026;               // character of that hole pattern on the 026 keypunch
  char c029;               // character of that hole pattern on the 029 keypunch
};

// Letters, digits, blank and $ * , - . / : _ are the same on both keypunches.
inline constexpr std::array<PunchPair, 17> kDifferingPunches = {{
    {"3-8", '=', '#'},
    {"4-8", '"', '@'},
    {"5-8", '@', '\''},
    {"6-8", '%', '='},
    {"7-8", '[', '"'},
    {"0-2-8", ']', '\\'},
    {"0-4-8", '(', '%'},
    {"0-6-8", '#', '>'},
    {"0-7-8", '&', '?'},
    {"11-5-8", '\'', ')'},
    {"11-6-8", '?', ';'},
    {"11-7-8", '>', '^'},
    {"12", '+', '&'},
    {"12-4-8", ')', '<'},
    {"12-5-8", '\\', '('},
    {"12-6-8", '^', '+'},
    {"12-7-8", ';', '!'},
}};

// 029 character read from the card -> character the 026 keypunch punched with those holes.
// Characters without a differing punch map to themselves.
constexpr std::array<char, 128> make_029_to_026() {
  std::array<char, 128> table{};
  for (int c = 0; c < 128; ++c) table[static_cast<std::size_t>(c)] = static_cast<char>(c);
  for (const auto& p : kDifferingPunches) {
    table[static_cast<unsigned char>(p.c029)] = p.c026;
  }
  return table;
}

inline constexpr std::array<char, 128> k029To026 = make_029_to_026();

// The character an 026-punched card meant, given the character read as 029 text.
constexpr char from_026_read_as_029(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 128 ? k029To026[u] : c;
}

}  // namespace dynalist::card
