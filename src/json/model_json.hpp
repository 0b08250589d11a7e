// The model of a job (deck::Run) as JSON for modern users, and as a card deck. The JSON
// schema ("dynalist-model", version 1) is documented with a full example in docs/json.md.
// No JSON library appears here: only std::string and the model types.
#pragma once

#include <string>
#include <string_view>

#include "deck/model.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::json {

// Pretty JSON (2-space indent, keys in a fixed order, ends with a newline).
std::string run_to_json(const deck::Run& run);

// Reads a model file. Every error (bad JSON, missing required field, wrong type, matrix
// row of the wrong length, size beyond the deck limits, inconsistent counts) is reported
// into the sink with SourceRef.json_path naming the value ("/steps/2/component/nj");
// all that can be found are collected, then diag::InputError is thrown. Each step's
// Origins name the JSON path of every element read, so run-time errors can too.
deck::Run run_from_json(const std::string& path, std::string_view text, diag::Sink& sink);

// A card deck obeying every card rule (DECK.md): control cards, 7/8/9, the title card,
// the NAMELIST groups with every DYNALIST card starting in column 2, at most 80 columns,
// only non-zero array elements punched, lists broken after a comma, REAL values that read
// back to the same double, then 6/7/8/9. See docs/json.md for the choices made.
// Throws std::invalid_argument for a model no deck can express (a title longer than 79
// characters, a non-finite value).
std::string run_to_deck(const deck::Run& run);

}  // namespace dynalist::json
