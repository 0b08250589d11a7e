// Names of the TVS car's 18 spatial coordinates (front truck 1-8, body 9-10, rear truck
// 11-18, as Table 9 lists them) and the label of a tracked mode from its dominant coordinate.
#pragma once

#include <string>
#include <vector>

#include "hunt/tracking.hpp"

namespace dynalist::hunt {

// "front truck, front wheelset, lateral", "body, yaw", ... for a 0-based index 0..17.
std::string coordinate_label(int index);

// One label per track: the coordinate that dominates most of its points (ties: the one met
// first). Tracks that would share a label get " #2", " #3", ... in track order.
std::vector<std::string> track_labels(const std::vector<Track>& tracks);

}  // namespace dynalist::hunt
