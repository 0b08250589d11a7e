// The edit descriptors: printf supplies the digits (correctly rounded, carries included),
// this file rearranges them into the CDC field.
#include "listing/edit.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace dynalist::listing {
namespace {

constexpr int kMaxFractionDigits = 60;

std::size_t width_of(int w) {
  if (w <= 0) throw std::invalid_argument("edit descriptor: field width must be positive");
  return static_cast<std::size_t>(w);
}

// Right-justify text in w columns, or fill the field with '*' when it does not fit.
std::string justify(std::string_view text, int w) {
  const std::size_t width = width_of(w);
  if (text.size() > width) return std::string(width, '*');
  return std::string(width - text.size(), ' ') + std::string(text);
}

// NaN and infinities print the CDC's own way: I for indefinite, R for out of range.
std::string special(double x, int w) {
  if (std::isnan(x)) return justify("I", w);
  return justify(x > 0 ? "R" : "-R", w);
}

std::string printf_e(double x, int d) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*E", d, x);
  if (n < 0 || n >= static_cast<int>(sizeof buf))
    throw std::invalid_argument("format_e: d too large");
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace

std::string format_e(double x, int w, int d) {
  width_of(w);
  if (d < 0) throw std::invalid_argument("format_e: d must be >= 0");
  if (!std::isfinite(x)) return special(x, w);
  if (x == 0.0) return justify("0.", w);

  const std::string digits = printf_e(x, d);  // "-5.25793E+01", "1.00000E+100"
  const std::size_t e_at = digits.find('E');
  std::string mantissa = digits.substr(0, e_at);
  if (d == 0) mantissa += '.';  // FORTRAN always prints the point
  const int exponent = std::atoi(digits.c_str() + e_at + 1);
  const char sign = exponent < 0 ? '-' : '+';
  const int magnitude = std::abs(exponent);

  char tail[16];
  if (magnitude <= 99) {
    std::snprintf(tail, sizeof tail, "E%c%02d", sign, magnitude);
  } else {  // no room for the E: the sign marks the exponent
    std::snprintf(tail, sizeof tail, "%c%03d", sign, magnitude);
  }
  return justify(mantissa + tail, w);
}

std::string format_i(long long v, int w) {
  return justify(std::to_string(v), w);
}

std::string format_f(double x, int w, int d) {
  width_of(w);
  if (d < 0) throw std::invalid_argument("format_f: d must be >= 0");
  if (!std::isfinite(x)) return special(x, w);
  // std::to_chars is exactly printf("%.*f"): correctly rounded, and no truncation to guard.
  char buf[400];  // 309 integer digits of DBL_MAX, the point, at most kMaxFractionDigits
  if (d > kMaxFractionDigits) throw std::invalid_argument("format_f: d too large");
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, d);
  if (ec != std::errc{}) throw std::invalid_argument("format_f: value does not convert");
  std::string text(buf, end);
  if (text.front() == '-' && text.find_first_of("123456789") == std::string::npos) {
    text.erase(0, 1);  // "-0.00": no minus on a value that prints as zero
  }
  if (d == 0) text += '.';
  return justify(text, w);
}

std::string format_e_list(std::span<const double> xs, int w, int d) {
  std::string out;
  for (double x : xs) out += format_e(x, w, d);
  return out;
}

std::string format_i_list(std::span<const int> vs, int w) {
  std::string out;
  for (int v : vs) out += format_i(v, w);
  return out;
}

}  // namespace dynalist::listing
