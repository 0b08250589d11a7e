// Speed ranges and grids in ft/s and mph: see speeds.hpp.
#include "hunt/speeds.hpp"

#include <charconv>
#include <cstdio>

#include "hunt/sweep.hpp"

namespace dynalist::hunt {

namespace {

bool parse_number(std::string_view text, double& x) {
  if (text.empty() || text.front() == '+') return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), x);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

std::optional<SpeedRange> parse_speed_range(std::string_view text) {
  SpeedRange r;
  constexpr std::string_view mph = "mph:";
  if (text.substr(0, mph.size()) == mph) {
    r.unit = SpeedUnit::mph;
    text.remove_prefix(mph.size());
  }
  const auto c1 = text.find(':');
  if (c1 == std::string_view::npos) return std::nullopt;
  const auto c2 = text.find(':', c1 + 1);
  if (c2 == std::string_view::npos || text.find(':', c2 + 1) != std::string_view::npos) {
    return std::nullopt;
  }
  if (!parse_number(text.substr(0, c1), r.from) ||
      !parse_number(text.substr(c1 + 1, c2 - c1 - 1), r.to) ||
      !parse_number(text.substr(c2 + 1), r.step)) {
    return std::nullopt;
  }
  return r;
}

SpeedGrid make_speed_grid(const SpeedRange& range) {
  SpeedGrid g;
  g.unit = range.unit;
  const std::vector<double> given = speed_grid(range.from, range.to, range.step);
  if (range.unit == SpeedUnit::ft_per_s) return speed_grid_ft_s(given);
  g.mph = given;
  g.ft_s.reserve(given.size());
  for (double v : given) g.ft_s.push_back(v * 22.0 / 15.0);  // 60 mph = 88 ft/s exactly
  return g;
}

SpeedGrid speed_grid_ft_s(std::vector<double> ft_s) {
  SpeedGrid g;
  g.ft_s = std::move(ft_s);
  g.mph.reserve(g.ft_s.size());
  for (double v : g.ft_s) g.mph.push_back(v * 15.0 / 22.0);  // 88 ft/s = 60 mph exactly
  return g;
}

std::string format_speed(double ft_s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f ft/s (%.2f mph)", ft_s, ft_s * mph_per_ft_per_s);
  return buf;
}

}  // namespace dynalist::hunt
