// The hunting analysis as data: JSON (for programs) and CSV (for spreadsheets), and the
// one-screen text summary the command prints.
#pragma once

#include <string>

#include "hunt/result.hpp"

namespace dynalist::hunt {

// {"vehicle", "truck_modes_kept", "speeds": [...], "modes": [{"mode", "label", "points":
// [{"speed", "real", "imag", "frequency_hz", "damping_ratio_report", "damping_ratio"}]}],
// "critical_speeds": [{"speed", "frequency_hz", "mode", "mode_index", "direction", "real",
// "imag"}], "critical_speed": the lowest destabilizing one or null}. damping_ratio_report is
// null for a real root.
std::string hunt_to_json(const HuntResult& r);

// speed,mode,label,real,imag,frequency_hz,damping_ratio_report,damping_ratio
// one row per speed and mode, by speed then mode; an empty field for a real root's ratio.
std::string hunt_to_csv(const HuntResult& r);

// What `dynalist hunt` prints: the sweep, the modes at the first and last speed, every
// crossing and the critical speed.
std::string hunt_summary(const HuntResult& r);

// Shortest round-trip decimal form of x ("450", "0.025", "1.3333333333333333e+04" style).
std::string shortest(double x);

}  // namespace dynalist::hunt
