#include "hunt/labels.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string_view>

namespace dynalist::hunt {

namespace {

// The truck's coordinates (truck_coordinate_names) split into the part and the motion;
// the two constraint coordinates are the body's motion seen at this truck.
constexpr std::array<std::string_view, 8> truck_parts = {
    "front wheelset, lateral", "front wheelset, yaw", "truck frame, lateral", "truck frame, yaw",
    "rear wheelset, lateral",  "rear wheelset, yaw",  "lateral at",           "yaw"};

}  // namespace

std::string coordinate_label(int index) {
  if (index >= 0 && index < 8) {
    if (index == 6) return "body, lateral at front truck";
    if (index == 7) return "body, yaw";
    return "front truck, " + std::string(truck_parts[static_cast<std::size_t>(index)]);
  }
  if (index == 8) return "body, lateral";
  if (index == 9) return "body, yaw";
  if (index >= 10 && index < 18) {
    if (index == 16) return "body, lateral at rear truck";
    if (index == 17) return "body, yaw";
    return "rear truck, " + std::string(truck_parts[static_cast<std::size_t>(index - 10)]);
  }
  return "coordinate " + std::to_string(index + 1);
}

std::string mode_label(const ModeSample& m) {
  const int d = m.dominant;
  const auto n = static_cast<int>(m.shape.size());
  const bool truck_free = (d >= 0 && d < 6) || (d >= 10 && d < 16);
  if (n == 18 && truck_free) {
    const int partner = d < 10 ? d + 10 : d - 10;
    const cdouble top = m.shape[static_cast<std::size_t>(d)];
    const cdouble ratio =
        top == cdouble(0) ? cdouble(0) : m.shape[static_cast<std::size_t>(partner)] / top;
    if (std::abs(ratio) >= 0.5) {
      return "both trucks, " + std::string(truck_parts[static_cast<std::size_t>(d % 10)]);
    }
  }
  return coordinate_label(d);
}

std::vector<std::string> track_labels(const std::vector<Track>& tracks) {
  std::vector<std::string> labels;
  for (const auto& t : tracks) {
    std::map<std::string, int> count;
    std::string best;
    int best_count = 0;
    for (const auto& p : t.points) {
      const std::string l = mode_label(p.sample);
      if (++count[l] > best_count) {
        best_count = count[l];
        best = l;
      }
    }
    labels.push_back(best);
  }
  std::map<std::string, int> total, seen;
  for (const auto& l : labels) ++total[l];
  for (auto& l : labels) {
    if (total[l] > 1) {
      const int n = ++seen[l];
      if (n > 1) l += " #" + std::to_string(n);
    }
  }
  return labels;
}

}  // namespace dynalist::hunt
