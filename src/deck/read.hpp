// Reading a whole deck file into a Run: card reader -> NAMELIST grammar -> deck builder.
// Every diagnostic goes into the sink (warnings, and notes such as the charset chosen or
// the implied 6/7/8/9); on any error read_deck throws diag::InputError after collecting
// all of them (the sink keeps at most its limit, 50 by default).
#pragma once

#include <string>
#include <string_view>

#include "card/reader.hpp"
#include "deck/model.hpp"
#include "diag/diagnostic.hpp"

namespace dynalist::deck {

Run read_deck(const std::string& path, std::string_view bytes, const card::ReadOptions& options,
              diag::Sink& sink);
// The same without the throw, for a caller that shows what it can of a deck with errors (the
// listing of a failed job): `run` holds whatever was built (the job cards, the title, the
// steps), the sink says what is wrong with it.
void read_deck_into(Run& run, const std::string& path, std::string_view bytes,
                    const card::ReadOptions& options, diag::Sink& sink);
// Loads the file first; a file that cannot be read is an error (InputError).
Run read_deck_file(const std::string& path, const card::ReadOptions& options, diag::Sink& sink);

}  // namespace dynalist::deck
