// The tolerant reader of listings: the program's own, or a scan or transcription of a 1974
// printout, into the blocks of listing_model.hpp. It expects what archives hold: carriage
// control present or lost, blank lines, page numbers and running headers ("- 12 -",
// "Table 4 (Continued)"), spacing collapsed to one blank or to tabs, headings on one line
// with what follows them, converter marks (`#### EIGENVALUES`, HTML tags, markdown escapes),
// fixed fields run together, and the OCR confusions of number_text.hpp. Anything it does
// not recognise is skipped; it never fails.
#pragma once

#include <string_view>

#include "archive/listing_model.hpp"

namespace dynalist::archive {

Listing read_listing(std::string_view text);

}  // namespace dynalist::archive
