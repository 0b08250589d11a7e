// Numbers as a listing prints them (LISTING.md's edit descriptors) and as a scan of one
// holds them: 1PEw.d (`-5.257933E+01`, `1.00000+100`), `0.` for zero, F (`1.00`), I
// (`    8`), `I` / `R` / `-R` / `***` (and a transcription's lower-case `e`); fixed fields
// run together (`0.-1.55000E+03`); and the
// OCR confusions repaired inside a number where the result is well formed (',' for '.',
// 'O' or 'C' for '0', 'l' or 'I' for '1', and their Greek and Cyrillic look-alikes).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::archive {

// One number found in a token.
struct NumberText {
  std::string text;     // the part of the token it came from, as printed
  std::string read_as;  // after OCR repairs
  double value = 0.0;
  enum class Form { e_format, zero, fixed, integer, special } form = Form::e_format;
};

// The numbers a whitespace-free token holds, or nothing when it is not numbers (a word,
// punctuation, a date). A repair is tried only when the token does not read as it is.
std::optional<std::vector<NumberText>> read_numbers(std::string_view token);

// The token with the Unicode look-alikes of ASCII letters and dashes replaced (Greek and
// Cyrillic O and C, en dash, minus sign, ...) and any other non-ASCII byte made '?'. The
// result is ASCII; `origin` (if given) maps each of its characters to its byte in token.
std::string ascii_lookalikes(std::string_view token, std::vector<std::size_t>* origin = nullptr);

// Half a unit in the last printed digit of a number's text (0 for an integer or special).
double half_unit(std::string_view read_as);

}  // namespace dynalist::archive
