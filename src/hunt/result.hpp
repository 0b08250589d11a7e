// Everything a hunting analysis produces, as the outputs (JSON, CSV, plot, summary) see it.
#pragma once

#include <string>
#include <vector>

#include "hunt/critical.hpp"
#include "hunt/tracking.hpp"

namespace dynalist::hunt {

struct HuntResult {
  std::string vehicle_name;
  int truck_modes_kept = 0;
  std::vector<double> speeds;       // ft/s, ascending
  std::vector<Track> tracks;        // "modes" of the outputs, in this order
  std::vector<std::string> labels;  // one per track
  std::vector<Crossing> crossings;  // sorted by speed
};

inline constexpr double mph_per_ft_per_s = 3600.0 / 5280.0;

}  // namespace dynalist::hunt
