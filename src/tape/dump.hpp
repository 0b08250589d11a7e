// Printing a tape for people (listing style) and for programs (JSON), for
// `dynalist tape dump FILE [--json]`.
#pragma once

#include <string>

#include "tape/tape_file.hpp"

namespace dynalist::tape {

// Listing style: ASA carriage control in column 1, upper case, a header block, then one
// block per component (name, NJ/NCON/NRIGS/NFREE, dropped infinite eigenvalues, one line per
// mode: its number, its segment-1 number, its eigenvalue in 1PE14.6-like form).
std::string dump_listing(const Tape& tape);

// Every field of the tape as JSON (format "dynalist-tape"): see docs/tape.md. Doubles are
// written in shortest round-trip form; NaN and infinities (never on a valid tape) as null.
std::string dump_json(const Tape& tape);

}  // namespace dynalist::tape
