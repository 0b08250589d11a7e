#include "hunt/critical.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>

#include "hunt/root_finding.hpp"

namespace dynalist::hunt {

namespace {

// Follows one mode through the refinement: each new speed is matched by MAC against the
// mode's sample at the nearest speed solved so far (the bracket ends at first).
class ModeFollower {
 public:
  ModeFollower(const ModeSolver& solve, double a, const ModeSample& at_a, double b,
               const ModeSample& at_b)
      : solve_(solve) {
    known_[a] = at_a;
    known_[b] = at_b;
  }

  double sigma(double speed) {
    const ModeSample& ref = nearest(speed);
    std::vector<ModeSample> modes = solve_(speed);
    const int k = best_match(ref, modes);
    if (k < 0) return std::nan("");
    known_[speed] = modes[static_cast<std::size_t>(k)];
    return known_[speed].lambda.real();
  }

  const ModeSample& at(double speed) { return nearest(speed); }

 private:
  const ModeSample& nearest(double speed) const {
    auto hi = known_.lower_bound(speed);
    if (hi == known_.end()) return std::prev(hi)->second;
    if (hi == known_.begin()) return hi->second;
    auto lo = std::prev(hi);
    return (speed - lo->first <= hi->first - speed) ? lo->second : hi->second;
  }

  const ModeSolver& solve_;
  std::map<double, ModeSample> known_;
};

}  // namespace

std::vector<Crossing> find_crossings(const std::vector<Track>& tracks,
                                     const std::vector<double>& speeds, const ModeSolver& solve,
                                     double xtol) {
  std::vector<Crossing> out;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const auto& pts = tracks[t].points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const double s0 = pts[k].sample.lambda.real(), s1 = pts[k + 1].sample.lambda.real();
      const bool up = s0 < 0 && s1 >= 0, down = s0 >= 0 && s1 < 0;
      if (!up && !down) continue;
      const double a = speeds[static_cast<std::size_t>(pts[k].speed_index)];
      const double b = speeds[static_cast<std::size_t>(pts[k + 1].speed_index)];
      ModeFollower follow(solve, a, pts[k].sample, b, pts[k + 1].sample);
      RootResult r = brent_zero([&](double v) { return follow.sigma(v); }, a, b, s0, s1, xtol);
      Crossing c;
      c.speed = r.x;
      c.lambda = follow.at(r.x).lambda;
      c.frequency_hz = frequency_hz(c.lambda);
      c.track = static_cast<int>(t);
      c.destabilizing = up;
      c.evaluations = r.evaluations;
      out.push_back(c);
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Crossing& x, const Crossing& y) { return x.speed < y.speed; });
  return out;
}

const Crossing* critical_speed(const std::vector<Crossing>& crossings) {
  for (const auto& c : crossings) {
    if (c.destabilizing) return &c;
  }
  return nullptr;
}

}  // namespace dynalist::hunt
