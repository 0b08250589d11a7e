// Fuzzes the card reader, the NAMELIST grammar and the deck builder together: any bytes must
// give a Run or diagnostics ending in InputError, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "deck/read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (auto charset : {dynalist::card::Charset::auto_detect, dynalist::card::Charset::c026}) {
    dynalist::diag::Sink sink;
    try {
      (void)dynalist::deck::read_deck("fuzz.deck", bytes, {charset, size % 2 == 0}, sink);
    } catch (const dynalist::diag::InputError&) {
    }
  }
  return 0;
}
