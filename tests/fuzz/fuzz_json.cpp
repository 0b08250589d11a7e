// Fuzzes the JSON model reader, and the deck writer on whatever it accepts: a model read
// from JSON must either be written as a deck or be refused as inexpressible.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "json/model_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  dynalist::diag::Sink sink;
  try {
    auto run = dynalist::json::run_from_json("fuzz.json", text, sink);
    (void)dynalist::json::run_to_json(run);
    try {
      (void)dynalist::json::run_to_deck(run);
    } catch (const std::invalid_argument&) {
    }
  } catch (const dynalist::diag::InputError&) {
  }
  return 0;
}
