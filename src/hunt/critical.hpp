// Critical speeds: every speed where a tracked mode's real part (so its damping ratio
// sigma/|omega|) changes sign between two sweep speeds is refined by Brent's method on that
// mode, re-solving the vehicle at intermediate speeds and following the mode there by MAC
// from the nearest speed already solved.
#pragma once

#include <functional>
#include <vector>

#include "hunt/modes.hpp"
#include "hunt/tracking.hpp"

namespace dynalist::hunt {

// The modes (imag >= 0 members) of the vehicle at one speed.
using ModeSolver = std::function<std::vector<ModeSample>(double speed)>;

struct Crossing {
  double speed = 0;  // ft/s
  cdouble lambda;    // the mode's root there (real part ~ 0)
  double frequency_hz = 0;
  int track = 0;              // index into the tracks
  bool destabilizing = true;  // damping ratio goes from negative to positive with speed
  int evaluations = 0;        // vehicle solutions the refinement needed
};

// All crossings, sorted by speed. xtol: width of the final bracket, ft/s.
std::vector<Crossing> find_crossings(const std::vector<Track>& tracks,
                                     const std::vector<double>& speeds, const ModeSolver& solve,
                                     double xtol = 1e-3);

// The lowest destabilizing crossing, or nullptr.
const Crossing* critical_speed(const std::vector<Crossing>& crossings);

}  // namespace dynalist::hunt
