// NAMELIST constants: the punched text of a value -> an integer or a real constant.
// Integer: [sign] digits. Real: [sign] digits '.' [digits] | [sign] '.' digits, or either
// (or plain digits) followed by an exponent E/D [sign] digits: 1.33E4 -5E5 2.82E+05 60. .5
// Anything else is malformed (6O.); NAN, INF are names, not numbers (FORTRAN has no such
// constants). Overflow is an error; a nonzero constant that underflows to zero a warning.
#pragma once

#include <string>
#include <string_view>

namespace dynalist::namelist {

struct Literal {
  enum class Kind { integer, real, invalid };
  Kind kind = Kind::invalid;
  long long integer = 0;  // Kind::integer
  double real = 0.0;      // Kind::real (and integer, converted, for convenience)
  bool is_integer() const { return kind == Kind::integer; }
  bool is_real() const { return kind == Kind::real; }
  bool valid() const { return kind != Kind::invalid; }
};

struct LiteralResult {
  Literal literal;
  enum class Problem {
    none,
    malformed,
    name_not_number,
    overflow,
    underflow
  } problem = Problem::none;
  std::string message;  // for problem != none (underflow: a warning; the value is 0)
};

LiteralResult parse_literal(std::string_view text);

// 'text' in quotes, for messages. (Built by appending: g++ 12 at -O2 gives a false
// -Wrestrict on "'" + std::string(...), GCC bug 105329.)
std::string quoted(std::string_view text);

}  // namespace dynalist::namelist
