// The hunting analysis as data, written as the sweep streams by: JSON (for programs) and CSV
// (for spreadsheets), each row as its speed is solved, through io::CheckedFile; and the
// one-screen text summary the command prints.
#pragma once

#include <memory>
#include <string>

#include "hunt/analysis.hpp"
#include "hunt/result.hpp"

namespace dynalist::hunt {

// {"format": "dynalist-hunt", "version": 2, "vehicle", "truck_modes_kept", "units",
//  "speeds_given_in", "points": [{"speed", "speed_mph", "modes": [{"mode", "real", "imag",
//  "frequency_hz", "damping_ratio", "damping_ratio_report", "time_constant_s",
//  "second_real"}]}], then "neutral_tolerance", "label_reference", "modes" (labels and the
//  summary per mode), "crossings", "critical_speed" (with the critical mode's shape) or null}.
// docs/hunting.md describes every field.
std::unique_ptr<RowWriter> json_writer(const std::string& path);

// speed_ft_s,speed_mph,mode,real,imag,frequency_hz,damping_ratio,damping_ratio_report,
// time_constant_s,second_real: one row per speed and mode, by speed then mode.
std::unique_ptr<RowWriter> csv_writer(const std::string& path);

// What `dynalist hunt` prints: the sweep, each mode's summary, every crossing, neutral modes
// and the critical speed.
std::string hunt_summary(const HuntResult& r);

// Shortest round-trip decimal form of x ("450", "0.025", "1.3333333333333333e+04" style).
std::string shortest(double x);

}  // namespace dynalist::hunt
