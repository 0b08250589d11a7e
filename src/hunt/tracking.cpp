#include "hunt/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "hunt/assignment.hpp"

namespace dynalist::hunt {

std::vector<std::vector<double>> mac_matrix(const std::vector<ModeSample>& from,
                                            const std::vector<ModeSample>& to) {
  std::vector<std::vector<double>> m(from.size(), std::vector<double>(to.size()));
  for (std::size_t r = 0; r < from.size(); ++r) {
    for (std::size_t c = 0; c < to.size(); ++c) m[r][c] = mac(from[r].shape, to[c].shape);
  }
  return m;
}

int best_match(const ModeSample& reference, const std::vector<ModeSample>& candidates) {
  int best = -1;
  double best_mac = -1;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double m = mac(reference.shape, candidates[k].shape);
    if (m > best_mac) {
      best_mac = m;
      best = static_cast<int>(k);
    }
  }
  return best;
}

std::vector<Track> track_modes(const std::vector<SpeedModes>& sweep,
                               const TrackingOptions& options) {
  std::vector<Track> tracks;
  std::vector<std::size_t> active;  // indices into tracks, those that reached the last speed
  for (std::size_t k = 0; k < sweep.size(); ++k) {
    const auto& now = sweep[k].modes;
    std::vector<char> taken(now.size(), 0);
    std::vector<std::size_t> still_active;
    if (!active.empty() && !now.empty()) {
      std::vector<ModeSample> last;
      for (std::size_t t : active) last.push_back(tracks[t].points.back().sample);
      const auto macs = mac_matrix(last, now);
      const auto assigned = max_score_assignment(macs);
      for (std::size_t r = 0; r < active.size(); ++r) {
        const int c = assigned[r];
        if (c < 0 || macs[r][static_cast<std::size_t>(c)] < options.min_mac) continue;
        tracks[active[r]].points.push_back({static_cast<int>(k), now[static_cast<std::size_t>(c)]});
        taken[static_cast<std::size_t>(c)] = 1;
        still_active.push_back(active[r]);
      }
    }
    for (std::size_t c = 0; c < now.size(); ++c) {
      if (taken[c]) continue;
      tracks.push_back(Track{{{static_cast<int>(k), now[c]}}});
      still_active.push_back(tracks.size() - 1);
    }
    active = std::move(still_active);
  }
  std::stable_sort(tracks.begin(), tracks.end(), [](const Track& a, const Track& b) {
    const auto& pa = a.points.front();
    const auto& pb = b.points.front();
    if (pa.speed_index != pb.speed_index) return pa.speed_index < pb.speed_index;
    return std::abs(pa.sample.lambda.imag()) < std::abs(pb.sample.lambda.imag());
  });
  return tracks;
}

}  // namespace dynalist::hunt
