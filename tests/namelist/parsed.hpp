// What the grammar makes of a few cards (029 text): the input, and every diagnostic.
#pragma once

#include <string>
#include <vector>

#include "card/reader.hpp"
#include "namelist/parse.hpp"

namespace dynalist::namelist::testing {

struct Parsed {
  diag::Sink sink{1000};
  card::CardDeck deck;
  Input input;
  explicit Parsed(const std::vector<std::string>& cards) {
    std::string bytes;
    for (const auto& c : cards) bytes += c + "\n";
    card::ReadOptions o;
    o.charset = card::Charset::c029;
    deck = card::read_cards("g.deck", bytes, o, sink);
    card::Reporter report(sink, &deck);
    input = parse(deck, report);
  }
  std::vector<diag::Diagnostic> of(diag::Severity s) const {
    std::vector<diag::Diagnostic> out;
    for (const auto& d : sink.all())
      if (d.severity == s) out.push_back(d);
    return out;
  }
  std::vector<diag::Diagnostic> errors() const { return of(diag::Severity::error); }
  std::vector<diag::Diagnostic> warnings() const { return of(diag::Severity::warning); }
};

}  // namespace dynalist::namelist::testing
