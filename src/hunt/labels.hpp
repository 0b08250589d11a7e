// Names of the TVS car's 18 spatial coordinates (front truck 1-8, body 9-10, rear truck
// 11-18, as Table 9 lists them) and the label of a tracked mode from its dominant coordinate.
#pragma once

#include <string>
#include <vector>

#include "hunt/tracking.hpp"

namespace dynalist::hunt {

// "front truck, front wheelset, lateral", "body, yaw", ... for a 0-based index 0..17.
std::string coordinate_label(int index);

// The label of one mode from its dominant coordinate. The two trucks are nearly uncoupled
// through the heavy body, so most truck modes come in pairs whose eigenvectors move both
// trucks alike: when the other truck's same coordinate is at least half the dominant one,
// the label says "both trucks, ..." instead of naming the (then arbitrary) larger truck.
// (No phase qualifier: in a complex mode the trucks' relative phase is anything.)
std::string mode_label(const ModeSample& m);

// One label per track: the mode_label of most of its points (ties: the one met first).
// Tracks that would share a label get " #2", " #3", ... in track order.
std::vector<std::string> track_labels(const std::vector<Track>& tracks);

}  // namespace dynalist::hunt
