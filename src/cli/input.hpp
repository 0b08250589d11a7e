// Loading a job from either form a user may hold: a card deck or a JSON model.
#pragma once

#include <string>
#include <vector>

#include "card/reader.hpp"
#include "deck/model.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::cli {

enum class InputKind { deck, json };

// A JSON model is recognised by its extension (.json) or, failing that, by a first
// non-blank byte of '{'. Anything else is a card deck.
InputKind detect_input_kind(const std::string& path, const std::string& bytes);

struct LoadedJob {
  deck::Run run;
  InputKind kind = InputKind::deck;
  std::vector<std::string> card_images;  // the deck's lines as read (for the listing's echo)
};

// Reads the file and parses it; diagnostics go to sink. Throws diag::InputError.
LoadedJob load_job(const std::string& path, const card::ReadOptions& options, diag::Sink& sink);

// What the listing can still show of a deck that did not read cleanly (load_job threw):
// its lines for the card echo, its control cards for the dayfile and its title card.
// Never throws; whatever cannot be recovered is left empty (a JSON model gives nothing).
LoadedJob salvage_job(const std::string& path, const card::ReadOptions& options);

// Reads a whole file; a missing or unreadable file is an input error naming it.
std::string read_file_bytes(const std::string& path, diag::Sink& sink);

}  // namespace dynalist::cli
