// Fuzzes what `compare` and `fix` read: any bytes as an archived listing (read, compared
// with themselves, reported) and as an OCR'd deck (repaired); never a crash, a hang or a
// sanitizer report, and a listing compared with itself never differs.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "archive/compare.hpp"
#include "archive/deck_fix.hpp"
#include "archive/listing_reader.hpp"
#include "archive/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dynalist::archive;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const Listing listing = read_listing(bytes);
  const Comparison c = compare(listing, listing, {});
  if (c.total().different != 0) std::abort();
  (void)text_report(c, listing, {"a", "b", "a listing"});
  (void)json_report(c, listing, {"a", "b", "a listing"});
  // A deck is a few thousand bytes; fix reads it again after each round of repairs.
  if (size <= 8192) (void)fix_deck("fuzz.deck", std::string(bytes), {});
  return 0;
}
