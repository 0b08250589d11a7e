// Following modes from speed to speed by their shapes, not by their sort order: at each step
// the MAC matrix between the previous speed's modes and this speed's is assigned one-to-one
// (Hungarian algorithm, largest total MAC). A pairing with MAC below min_mac ends the track
// and starts a new one (the mode changed character, or a pair of real roots became complex).
#pragma once

#include <vector>

#include "hunt/modes.hpp"

namespace dynalist::hunt {

struct TrackPoint {
  int speed_index = 0;  // into the sweep
  ModeSample sample;
};

// One mode over a run of consecutive speeds.
struct Track {
  std::vector<TrackPoint> points;
};

struct TrackingOptions {
  double min_mac = 0.1;
};

// Tracks in a fixed order: by the speed they start at, then by frequency there.
std::vector<Track> track_modes(const std::vector<SpeedModes>& sweep,
                               const TrackingOptions& options = {});

// The MAC matrix of two sets of modes (rows: from, columns: to).
std::vector<std::vector<double>> mac_matrix(const std::vector<ModeSample>& from,
                                            const std::vector<ModeSample>& to);

// Index into `candidates` of the mode that best matches `reference` by MAC (-1 if none).
int best_match(const ModeSample& reference, const std::vector<ModeSample>& candidates);

}  // namespace dynalist::hunt
