// Critical speeds: wherever a mode's real part sigma (its least stable root's) changes sign
// between two sweep speeds, the speed is refined by TOMS 748 (Boost.Math) on that mode,
// re-solving the vehicle at intermediate speeds and following the mode there by MAC from
// the nearest speed already solved. A real part within the rounding noise of zero
// (ModeState::stability_sign) is neutral: it is no sign, so noise never makes a crossing.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "hunt/modes.hpp"

namespace dynalist::hunt {

// The modes (imag >= 0 members) of the vehicle at one speed.
using ModeSolver = std::function<std::vector<ModeSample>(double speed)>;

// A change of sign found on the grid: the last speed with the old sign and the first with
// the new one (neutral speeds between them are skipped).
struct Bracket {
  int mode = 0;  // index of the mode
  bool destabilizing = true;
  double a = 0, b = 0;  // speeds, a < b
  double sigma_a = 0, sigma_b = 0;
  double target = 0;  // the real part sought: 0, or the noise's edge when a is neutral
  ModeSample at_a, at_b;
};

// A mode that grows at the first speed it is seen at (the sweep's first speed: unstable from
// below the range).
struct UnstableStart {
  int mode = 0;
  std::size_t speed_index = 0;
  double speed = 0;
  ModeSample sample;
};

// Fed with every speed's mode states in order; keeps the last non-neutral point of each
// mode, nothing that grows with the grid.
class CrossingDetector {
 public:
  void add(std::size_t speed_index, double speed, const std::vector<ModeState>& states);
  const std::vector<Bracket>& brackets() const { return brackets_; }
  const std::vector<UnstableStart>& unstable_starts() const { return unstable_starts_; }
  // Modes whose real part was within the noise at every speed they were seen at.
  std::vector<int> neutral_modes() const;

 private:
  struct Last {
    bool seen = false;
    int sign = 0;  // the last non-neutral sign, 0 before there is one
    double speed = 0, sigma = 0, noise = 0;
    ModeSample sample;  // the least stable root there
    bool all_neutral = true;
  };
  std::vector<Last> last_;
  std::vector<Bracket> brackets_;
  std::vector<UnstableStart> unstable_starts_;
};

struct Crossing {
  double speed = 0;  // ft/s
  cdouble lambda;    // the mode's root there (real part ~ 0)
  double frequency_hz = 0;
  int mode = 0;                // index of the mode
  bool destabilizing = true;   // the mode starts to grow with speed
  int evaluations = 0;         // vehicle solutions the refinement needed
  std::vector<cdouble> shape;  // the mode's eigenvector there
};

// The crossing inside `bracket`, to an interval of xtol ft/s.
Crossing refine_crossing(const Bracket& bracket, const ModeSolver& solve, double xtol = 1e-3);

// The speed at which the vehicle starts to hunt: the lowest destabilizing crossing, or a mode
// unstable at the first speed (below_range).
struct CriticalSpeed {
  bool below_range = false;
  double speed = 0;
  int mode = 0;
  cdouble lambda;
  std::vector<cdouble> shape;
};

// The lowest of the destabilizing crossings (sorted by speed) and the unstable starts.
std::optional<CriticalSpeed> critical_speed(const std::vector<Crossing>& crossings,
                                            const std::vector<UnstableStart>& starts,
                                            double first_speed);

}  // namespace dynalist::hunt
