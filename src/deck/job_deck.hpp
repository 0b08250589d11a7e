// The job deck: the control cards ahead of the first 7/8/9 (DECK.md), kept card by card,
// with the job card parsed (name, CM field length and T time limit, both octal, P).
#pragma once

#include "card/card.hpp"
#include "card/reporter.hpp"
#include "deck/model.hpp"

namespace dynalist::deck {

JobDeck build_job_deck(const card::CardDeck& deck, card::Reporter& report);

// The control statements known to the emulated SCOPE site (DECK.md's cards 1-8 and the
// usual companions); any other verb is a warning, not a stop.
bool is_known_control_verb(std::string_view verb);

}  // namespace dynalist::deck
