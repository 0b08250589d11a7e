// Names of the TVS car's 18 spatial coordinates (front truck 1-8, body 9-10, rear truck
// 11-18, as Table 9 lists them) and the labels of the vehicle's modes, read from their
// shapes at one reference speed, so that they stay fixed over the sweep and do not depend on
// the grid: what moves most (body, truck frame, wheelsets), how (lateral, yaw), and how the
// two trucks move relative to each other.
#pragma once

#include <string>
#include <vector>

#include "hunt/modes.hpp"

namespace dynalist::hunt {

// "front truck, front wheelset lateral", "body lateral", ... for a 0-based index 0..17 of a
// shape; with `nodes` damper nodes per truck (vehicle.hpp) each truck's nodes follow its 8
// coordinates ("front truck, damper node 1").
std::string coordinate_label(int index, int nodes = 0);
// The damper nodes per truck of a shape of `entries` coordinates (vehicle.hpp: each truck's
// nodes after its 8 coordinates): 0 for 18 entries, k for 18 + 2 k, -1 for another size.
int nodes_per_truck(std::size_t entries);

// The labels of every mode, and which modes are one physical mode of the two trucks.
struct ModeNames {
  std::vector<std::string> labels;    // one per mode: family, then the trucks' relation
  std::vector<int> family;            // per mode: index into families
  std::vector<std::string> families;  // "truck frame lateral", "body yaw", ...
  std::vector<int> twin;              // per mode: the same truck mode in the other truck, or -1
};

// From every mode's state at the reference speed (count 0: the mode has no root there).
//  - body: the body moves more than any truck coordinate: "body lateral" or "body yaw" (its
//    motion at the truck centres, in phase or opposed); "whole car lateral" when body, frames
//    and wheelsets all move alike (a free lateral translation, e.g. at zero conicity);
//  - a truck mode: the larger truck's largest coordinate: "truck frame lateral|yaw",
//    "wheelsets lateral|yaw in phase|in antiphase" (the truck's two wheelsets), or "front|rear
//    wheelset ..." when the other wheelset moves less than half as much; then how the trucks
//    move: "front truck" / "rear truck" (the other less than half), "trucks in phase" (within
//    10 deg), "trucks in antiphase" (within 10 deg of 180), else "rear truck N deg ahead" or
//    "behind" (the phase of the rear truck's motion against the front truck's).
// Two modes of one family and nearest roots (within 2 %) are twins: the same truck mode in
// each truck. Families that would share a name get their frequency there ("(14.6 Hz)").
ModeNames name_modes(const std::vector<ModeState>& at_reference);

}  // namespace dynalist::hunt
