// Following the vehicle's physical modes from speed to speed by their shapes, not by their
// sort order. A mode holds two roots: a complex pair (one member kept) or, where it is
// overdamped, two real roots; so where a pair splits on the real axis or two real roots merge
// into a pair the mode goes on, and the number of modes stays half the number of roots.
// At each speed the MAC matrix between the last speed's roots and this speed's is assigned
// one-to-one (Hungarian algorithm, largest total MAC), each mode offering two places.
#pragma once

#include <vector>

#include "hunt/modes.hpp"

namespace dynalist::hunt {

struct TrackingOptions {
  // A pairing below this MAC is not trusted: the root is placed afterwards, into the mode of
  // largest MAC that still has room.
  double min_mac = 0.1;
};

class ModeTracker {
 public:
  explicit ModeTracker(TrackingOptions options = {}) : options_(options) {}

  // The next speed's roots (one member of each conjugate pair, imag >= 0, and the real
  // roots). Returns every mode's state there, index = mode number - 1; a mode without a root
  // at this speed has count 0. Modes are numbered as they first appear: at the first speed
  // by frequency (overdamped ones, frequency 0, first), later ones after them.
  const std::vector<ModeState>& add(std::vector<ModeSample> roots);

  const std::vector<ModeState>& states() const { return states_; }
  std::size_t mode_count() const { return states_.size(); }

 private:
  struct Entry {
    ModeSample sample;
    bool real = false;
    double norm2 = 0;
  };
  void start(std::vector<Entry> entries);
  void assign(std::vector<Entry> entries);

  TrackingOptions options_;
  std::vector<ModeState> states_;     // at the last speed
  std::vector<ModeState> reference_;  // each mode's last state with a root (count > 0)
  std::vector<std::array<double, 2>> reference_norm2_;
};

// The MAC matrix of two sets of modes (rows: from, columns: to).
std::vector<std::vector<double>> mac_matrix(const std::vector<ModeSample>& from,
                                            const std::vector<ModeSample>& to);

// Index into `candidates` of the mode that best matches `reference` by MAC (-1 if none).
int best_match(const ModeSample& reference, const std::vector<ModeSample>& candidates);

// Every speed's mode states, tracked (tests and small grids; `hunt` tracks as it streams).
std::vector<std::vector<ModeState>> track_modes(const std::vector<SpeedModes>& sweep,
                                                const TrackingOptions& options = {});

}  // namespace dynalist::hunt
