// The speeds of a sweep as the user gives them: FROM:TO:STEP in ft/s (the report's unit), or
// mph:FROM:TO:STEP in miles per hour; the grid is kept in both units for the outputs.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::hunt {

inline constexpr double mph_per_ft_per_s = 15.0 / 22.0;  // 3600 s/h / 5280 ft/mile

enum class SpeedUnit { ft_per_s, mph };

struct SpeedRange {
  double from = 0, to = 0, step = 0;  // in `unit`
  SpeedUnit unit = SpeedUnit::ft_per_s;
};

// "FROM:TO:STEP" or "mph:FROM:TO:STEP"; empty if it is neither.
std::optional<SpeedRange> parse_speed_range(std::string_view text);

struct SpeedGrid {
  std::vector<double> ft_s;              // what the vehicle is solved at
  std::vector<double> mph;               // the same speeds in mph
  SpeedUnit unit = SpeedUnit::ft_per_s;  // the unit the grid was given in (exact there)
};

// FROM, FROM+STEP, ... TO in the range's unit (speed_grid), converted to the other.
SpeedGrid make_speed_grid(const SpeedRange& range);
// The grid of ft/s speeds, with mph beside them.
SpeedGrid speed_grid_ft_s(std::vector<double> ft_s);

// "707.27 ft/s (482.23 mph)"
std::string format_speed(double ft_s);

}  // namespace dynalist::hunt
