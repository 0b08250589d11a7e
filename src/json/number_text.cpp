// Spelling numbers for cards (REAL constants that read back to the same double) and names.
#include "json/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace dynalist::json {

namespace {

// The shortest round-trip significant digits of |v| (no leading/trailing zeros) and the
// decimal exponent of the first digit: v = d1.d2d3... x 10^exponent.
void shortest_digits(double v, std::string& digits, int& exponent) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::scientific);
  const std::string s(buf, r.ptr);  // "1.33e+04" or "5e+05"
  const auto e = s.find('e');
  digits.clear();
  for (std::size_t i = 0; i < e; ++i) {
    if (s[i] != '.') digits += s[i];
  }
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  exponent = std::stoi(s.substr(e + 1));
}

}  // namespace

std::string fortran_real(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("a REAL constant must be finite");
  if (v == 0.0) return "0.";
  std::string digits;
  int exponent = 0;
  shortest_digits(v, digits, exponent);
  const int n = static_cast<int>(digits.size());
  const std::string sign = v < 0 ? "-" : "";

  std::string fixed;
  if (exponent >= n - 1) {
    fixed = digits + std::string(static_cast<std::size_t>(exponent - (n - 1)), '0') + ".";
  } else if (exponent >= 0) {
    const auto point = static_cast<std::size_t>(exponent + 1);
    fixed = digits.substr(0, point) + "." + digits.substr(point);
  } else {
    fixed = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  }
  std::string scientific = digits.substr(0, 1);
  if (n > 1) scientific += "." + digits.substr(1);
  scientific += "E" + std::to_string(exponent);

  return sign + (fixed.size() <= scientific.size() ? fixed : scientific);
}

std::string name_text(double name) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", name);
  if (std::strtod(buf, nullptr) == name) return buf;
  const auto r = std::to_chars(buf, buf + sizeof buf, name);
  return std::string(buf, r.ptr);
}

std::optional<double> parse_name(std::string_view text) {
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace dynalist::json
