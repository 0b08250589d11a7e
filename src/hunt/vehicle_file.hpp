// Reading a vehicle file (format "dynalist-vehicle", version 1; see docs/hunting.md):
// Table 1's parameters by name, each {"value": number, "unit": "..."}. Units are checked,
// not converted: a value in another unit is an error naming its JSON path.
#pragma once

#include <string>

#include "diag/diagnostic.hpp"
#include "hunt/vehicle.hpp"

namespace dynalist::hunt {

// Parse `text` (the contents of `file`). Every problem is reported into `sink` with the file
// and the JSON pointer of the offending value; then diag::InputError is thrown.
Vehicle parse_vehicle(const std::string& text, const std::string& file, diag::Sink& sink);

// Read and parse the file (a file that cannot be read is an error in the sink, too).
Vehicle read_vehicle_file(const std::string& path, diag::Sink& sink);

}  // namespace dynalist::hunt
