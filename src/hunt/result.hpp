// Everything a hunting analysis keeps once the sweep has streamed by: per mode a summary, the
// modes at the reference speed (labels, frequencies at the critical speed), the crossings,
// the critical speed and a thinned copy of the curves for the plot. Nothing in it grows
// with the number of speeds beyond the plot's bounded sample.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hunt/critical.hpp"
#include "hunt/labels.hpp"
#include "hunt/modes.hpp"
#include "hunt/speeds.hpp"

namespace dynalist::hunt {

// A mode's roots at one speed without the shapes.
struct ModeRoots {
  int count = 0;
  std::array<cdouble, 2> roots{};
  static ModeRoots of(const ModeState& s) {
    ModeRoots r;
    r.count = s.count;
    for (int k = 0; k < s.count; ++k)
      r.roots[static_cast<std::size_t>(k)] = s.roots[static_cast<std::size_t>(k)].lambda;
    return r;
  }
  bool oscillatory() const { return count == 1 && roots[0].imag() != 0; }
};

struct ModeSummary {
  bool seen = false;
  double first_speed = 0, last_speed = 0;  // ft/s, where the mode has roots
  ModeRoots first, last;
  // The least damping ratio -sigma/|lambda| of its oscillating speeds, and where.
  bool oscillates = false;
  double least_damping = 0, least_damping_speed = 0;
  // A mode that never oscillates: its least stable real root, and where.
  double least_stable_real = 0, least_stable_real_speed = 0;
};

// Where the labels are read: the critical speed, the first speed when the vehicle is already
// unstable there, else the middle of the range.
enum class ReferenceKind { critical_speed, first_speed, mid_range };
inline const char* reference_name(ReferenceKind k) {
  return k == ReferenceKind::critical_speed ? "critical speed"
         : k == ReferenceKind::first_speed  ? "first speed"
                                            : "middle of the range";
}

// The curves of the plot at no more than plot_speeds_max speeds of the grid.
inline constexpr std::size_t plot_speeds_max = 4001;
struct PlotSample {
  double speed = 0;               // ft/s
  std::vector<cdouble> lead;      // per mode, its least stable root
  std::vector<char> oscillatory;  // per mode: a complex root there (drawn)
};

struct HuntResult {
  std::string vehicle_name;
  int truck_modes_kept = 0;
  int truck_modes = 0;  // all the truck has: 12, plus one per damper node (vehicle.hpp)
  bool zero_conicity = false;
  std::size_t speed_count = 0;
  double first_speed = 0, last_speed = 0, step = 0;  // ft/s
  SpeedUnit unit = SpeedUnit::ft_per_s;              // the unit the speeds were given in

  std::vector<ModeSummary> modes;  // index = mode number - 1
  ModeNames names;
  ReferenceKind reference_kind = ReferenceKind::mid_range;
  double reference_speed = 0;
  std::vector<ModeState> at_reference;  // every mode there (with shapes)

  std::vector<Crossing> crossings;  // sorted by speed
  std::optional<CriticalSpeed> critical;
  std::vector<int> neutral_modes;  // within the noise of zero at every speed

  std::vector<PlotSample> plot;

  const std::string& label(int mode) const {
    return names.labels.at(static_cast<std::size_t>(mode));
  }
};

}  // namespace dynalist::hunt
