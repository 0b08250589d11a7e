// Parse the DYNALIST cards of a deck into namelist::Input: the title card, then the
// NAMELIST groups. Every error is reported (card and column, through the Reporter) and
// the parse goes on at the next item or group, so that one run lists all of a deck's
// errors; the caller decides what to do when the sink has errors.
#pragma once

#include "card/card.hpp"
#include "card/data_text.hpp"
#include "card/reporter.hpp"
#include "namelist/input.hpp"

namespace dynalist::namelist {

// The deck's data cards: the first is the title card, the rest the NAMELIST input.
Input parse(const card::CardDeck& deck, card::Reporter& report);

// The NAMELIST input alone (no title card): the grammar text and its map to cards.
std::vector<Group> parse_groups(const card::DataText& text, card::Reporter& report);

}  // namespace dynalist::namelist
