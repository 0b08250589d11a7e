// The card reader: a deck file's bytes -> 80-column card images (card::CardDeck).
// Applies every card rule of DECK.md: card length, tabs, printable ASCII, CRLF, lower case,
// separator cards in their text forms, the control-card / DYNALIST-card split, the 026/029
// character set, the column-2 rule. Every finding goes to the Reporter; the reader never
// throws for bad input (read_deck decides when to stop).
#pragma once

#include <string>
#include <string_view>

#include "card/card.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::card {

struct ReadOptions {
  Charset charset = Charset::auto_detect;
  bool expand_tabs = false;
};

CardDeck read_cards(const std::string& file, std::string_view bytes, const ReadOptions& options,
                    diag::Sink& sink);

// Which separator a text line is (trailing blanks and a CR already removed), or data.
CardKind separator_kind(std::string_view line);

// The character set auto-detection picks for DYNALIST cards with these counts of '#' and
// '=' (an 026 deck read as 029 text has '#' where '=' must be, and no '=').
Charset detect_charset(std::size_t hashes, std::size_t equals);

const char* charset_name(Charset c);

}  // namespace dynalist::card
