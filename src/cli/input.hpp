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
  // The job as read. After errors, what the listing can still show: a deck's control cards,
  // title and steps as far as they were built; nothing of a JSON model that did not read.
  deck::Run run;
  InputKind kind = InputKind::deck;
  std::vector<std::string> card_images;  // the deck's lines as read (for the listing's echo)
};

// The whole file; false (and an error naming it) if it cannot be read.
bool read_file_bytes(const std::string& path, diag::Sink& sink, std::string& bytes);

// Reads the file once and parses it. Never throws for bad input: every diagnostic goes to the
// sink, and sink.has_errors() says whether the job can run. Running out of memory is an error
// too ("out of memory while reading the input").
LoadedJob load_job(const std::string& path, const card::ReadOptions& options, diag::Sink& sink);

// A model within the fixed limits (deck/limits.hpp) may still not fit this machine's memory
// (NJ=5000 needs 800 MB for its matrices alone): the error says so, `when` it happened.
std::string out_of_memory(const std::string& when);

// The diagnostics of the sink, each one that names a card of this job's deck given the card
// as punched: errors found after the deck was read (segments, tapes) name a card through the
// step's origins but carry no image, and every error shows its card and caret.
std::vector<diag::Diagnostic> with_card_images(const diag::Sink& sink, const std::string& file,
                                               const LoadedJob& job);

}  // namespace dynalist::cli
