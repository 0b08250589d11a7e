// The repairs a hint may offer for a card that OCR misread (DECK.md's NAMELIST text): each
// function gives the one sensible repair of a piece of card text, or nothing when there is
// none or more than one. Nothing here changes what is read; `dynalist fix` applies them.
// The confusions: '$' read as 'S' (SEND, SSTART), a letter misread in a name, ',' read as
// '.' or '+' inside a subscript or a value list, 'O' read for '0' inside a number.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.hpp"

namespace dynalist::namelist::repair {

// The names of `names` that `word` is one edit from (one letter changed, added or dropped),
// in the order given. The caller hints only when there is exactly one.
std::vector<std::string> one_edit_from(std::string_view word,
                                       const std::vector<std::string_view>& names);

// "did you mean NTYPE?" for one name, "did you mean ISYMC or ISYMK?" for several, empty
// for none.
std::string did_you_mean(const std::vector<std::string>& names);

// What a value list punched as one token may be made of when it is repaired.
struct ValueRules {
  bool integer_only = false;  // an INTEGER variable: every value an integer constant
  // At most this many values fit where the token starts (the rest of a column, the NCOMP
  // names of PRENAM, 1 for a scalar); unbounded when the values given set the length.
  long long room = std::numeric_limits<long long>::max();
  bool may_end_in_comma = false;  // the list ends after it (so '4.' may be '4,')
};

// A token that is not a constant (or not one of the variable's type) read as a list:
// each '.' or '+' may stand for a ',' and every 'O' for a '0' (a token with a digit).
// The repair is the list of well-formed constants with the fewest commas, if exactly one
// list has that fewest: "1+2+7" -> "1,2,7", "28OO." -> "2800.", "4.0" (INTEGER) -> "4,0",
// "1.00.2.00.1.00." (REAL, 3 values) -> "1.00,2.00,1.00,". Nothing for a token that is
// fine as it stands or has no such repair.
std::optional<std::string> value_list(std::string_view token, const ValueRules& rules);

// A subscript token with ',' read as '.' or '+' ("1.1" -> "1,1", "1+3" -> "1,3"), or 'O'
// for '0': positive integers, at most `room` of them.
std::optional<std::string> subscripts(std::string_view token, long long room);

// The group word of SEND, SSTART, SCOMPO, SEDITT, SSYN ('$' read as 'S'): "END", "START".
std::optional<std::string> misread_dollar(std::string_view word);

// The fix-it turning `old_text` (starting at `where`) into `new_text`: the smallest span
// that differs, with its column. Nothing if the two are the same.
std::optional<diag::FixIt> fixit(const diag::SourceRef& where, std::string_view old_text,
                                 std::string_view new_text);

// The hint's words for a repaired token: "did you mean '1,2,7'?".
std::string did_you_mean_text(std::string_view repaired);

}  // namespace dynalist::namelist::repair
