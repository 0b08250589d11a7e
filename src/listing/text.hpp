// Text that comes from outside the listing (card images, titles, messages) made fit for
// the printer: printable ASCII only, optionally upper case, wrapped to the print width.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynalist::listing {

// Every byte outside printable ASCII (tabs, CR, UTF-8) becomes '?'.
std::string printable(std::string_view text);

// printable(), then a-z to A-Z: the CDC printer had no lower case.
std::string upper_printable(std::string_view text);

// Splits text into lines of at most width characters, at blanks where it can
// (a word longer than width is cut). Never returns an empty vector.
std::vector<std::string> wrap(std::string_view text, std::size_t width);

}  // namespace dynalist::listing
