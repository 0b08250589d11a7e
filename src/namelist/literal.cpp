// NAMELIST constants: integer and real literal text to values, FORTRAN's rules.
#include "namelist/literal.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace dynalist::namelist {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_alpha(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

// The shape of a constant; true if well formed. real: it has a '.' or an exponent.
bool scan(std::string_view s, bool& real) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && is_digit(s[i])) ++i, ++digits;
  real = false;
  if (i < s.size() && s[i] == '.') {
    real = true;
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'E' || s[i] == 'D' || s[i] == 'e' || s[i] == 'd')) {
    real = true;
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && is_digit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

bool has_nonzero_digit(std::string_view s) {
  for (char c : s) {
    if (c == 'E' || c == 'D' || c == 'e' || c == 'd') break;
    if (c >= '1' && c <= '9') return true;
  }
  return false;
}

}  // namespace

std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.push_back('\'');
  out.append(text);
  out.push_back('\'');
  return out;
}

LiteralResult parse_literal(std::string_view text) {
  LiteralResult r;
  const std::string quoted = namelist::quoted(text);
  bool real = false;
  if (!scan(text, real)) {
    std::string_view body = text;
    if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
    if (!body.empty() && is_alpha(body[0])) {
      r.problem = LiteralResult::Problem::name_not_number;
      r.message = quoted + " is a name, not a number" +
                  std::string(body == "NAN" || body == "INF" || body == "INFINITY"
                                  ? " (FORTRAN has no NaN or infinity constants)"
                                  : "");
    } else {
      r.problem = LiteralResult::Problem::malformed;
      r.message = "malformed number " + quoted;
    }
    return r;
  }
  if (!real) {
    long long v = 0;
    const char* first = text.data();
    if (*first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
    if (ec == std::errc::result_out_of_range || ptr != text.data() + text.size()) {
      r.problem = LiteralResult::Problem::overflow;
      r.message = "integer constant " + quoted + " is too large";
      return r;
    }
    r.literal = {Literal::Kind::integer, v, static_cast<double>(v)};
    return r;
  }
  // strtod reads E exponents only: FORTRAN's D exponent (double precision) is the same here.
  std::string copy(text);
  for (char& c : copy)
    if (c == 'D' || c == 'd') c = 'E';
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (errno == ERANGE && std::isinf(v)) {
    r.problem = LiteralResult::Problem::overflow;
    r.message = "real constant " + quoted + " overflows (largest is about 1.8E308)";
    return r;
  }
  r.literal = {Literal::Kind::real, 0, v};
  if ((v == 0.0 || errno == ERANGE) && has_nonzero_digit(text)) {
    r.problem = LiteralResult::Problem::underflow;
    r.message = "real constant " + quoted + " underflows to zero";
    r.literal.real = 0.0;
  }
  return r;
}

}  // namespace dynalist::namelist
