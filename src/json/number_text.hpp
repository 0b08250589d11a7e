// How numbers are spelled in the files this module writes: REAL constants on cards (read
// back to the same double), component names ("1.00", F6.2, as the listing prints them).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace dynalist::json {

// A FORTRAN REAL constant that reads back to exactly v: the shortest round-trip digits,
// spelled with a decimal point or an exponent (60., 0.5, 5E5, 1.33E-4), the shorter of the
// two forms, the fixed one on a tie. v must be finite.
std::string fortran_real(double v);

// A component name: F6.2 without the padding ("1.00") when that reads back to the same
// double, otherwise the shortest round-trip form ("1.005").
std::string name_text(double name);

// The double a name string denotes, or nullopt if it is not a plain decimal number.
std::optional<double> parse_name(std::string_view text);

}  // namespace dynalist::json
