// Reading a whole deck file into a Run: card reader -> NAMELIST grammar -> deck builder.
// Every diagnostic goes into the sink (warnings, and notes such as the charset chosen or
// the implied 6/7/8/9); on any error read_deck throws diag::InputError after collecting
// all of them (at most the sink's limit, 50 by default).
#pragma once

#include <string>
#include <string_view>

#include "card/reader.hpp"
#include "deck/model.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::deck {

Run read_deck(const std::string& path, std::string_view bytes, const card::ReadOptions& options,
              diag::Sink& sink);
// Loads the file first; a file that cannot be read is an error (InputError).
Run read_deck_file(const std::string& path, const card::ReadOptions& options, diag::Sink& sink);

}  // namespace dynalist::deck
